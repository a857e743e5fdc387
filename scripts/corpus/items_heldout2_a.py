"""Heldout2 split (session 4, untouched), part A: ordinals, superlatives, middle.

Voices new to the corpus: asr (voice-assistant transcripts), elderly, teen-chat, lab-tech,
kitchen, warehouse, second-language; plus crowd descriptions of duplicates. Every expected
program is written from the schema's meaning and data/corpus/README.md's conventions, never
from a parser run. Scene frames: robot left = +y, front = nearer the robot (small x); the
standard camera and the user stand across the table (their left = -y, their front = large x).

Conventions applied here beyond data/corpus/README.md (each consistent with it; to be moved
into the README once the lead has scored the split):

- ASR homophones are corrected like typos ("write" = right, "blew" = blue, "read" = red,
  "too" = two); chat spellings: "u" / "ur" = you / your, "1" = one, "thats" / "isnt" =
  that's / isn't, "gimme" = give me, "plz" = please.
- Politeness also covers vocatives and set phrases: "dear", "be a love and", "would you be
  a dear and", "would you be so kind as to", "if it's no trouble", "if you would", "oh",
  "okay", "hey robot".
- "X goes in / on Y" = put X in / on Y; relocate, transfer, carry ... over to, stick X into,
  pack X into, toss X in = put; fetch me, pass me, hand X over = pick.
- "the last X on the right" = rightmost (like "the first X on the left" = leftmost);
  "counting from my left" = from my left; "most big" = largest, "more tall" (no "than") =
  tallest, "most near to Y" = closest_to Y, "most far from you" = backmost + robot cue;
  "nearest to the robot base" = nearest the robot.
- "every X" = count all; "besides the X" = except the X.
- A relative clause on a destination ("the pot that's in the sink") is an anchor of that
  anchor (relates = its index).
- A cue inside a put's phrase ("the second pipette from your left goes in the rack") is on
  both of its primitives, as dev's "put the lemon on my left side of the table".
- A colour that describes contents or a part ("the flask with the blue liquid", "the
  spectacles with the gold frame") is reported with its noun, not an attribute.
- An unsupported clause after a supported one is a top-level span; the supported put still
  executes when it does not depend on it ("put the pot on the stove and turn the burner on").
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

# --------------------------------------------------------------- ordinals
sec(H, "ordinal", "asr")
I("um can you grab the second mug from the left", pick(O("mug"), af=[("leftmost", 2)]),
  scene=S(*row("mug", 4), cam=False), out=["mug_2"],
  note="no camera, no user: only the robot frame; from the robot's left (+y): mug_1, mug_2")
I("pick up the third bottle from the right uh from your right", pick(O("bottle"), af=[("rightmost", 3)], cue="robot"),
  scene=S(*row("bottle", 4)), out=["bottle_2"],
  note="the repeated 'from your right' refines the first: robot frame; from the robot's right: 4, 3, 2")
I("take the fourth block from the left no the fourth from the right", pick(O("block"), af=[("rightmost", 4)]),
  scene=S(*row("block", 5, dy=-0.12), cam=False), out=["block_2"],
  note="self-correction: the later phrase replaces the retracted one; from the right: 5, 4, 3, 2")
I("grab the second can from the write", pick(O("can"), af=[("rightmost", 2)]),
  scene=S(*row("can", 4), cam=False), out=["can_3"], note="ASR homophone 'write' = right (corrected like a typo)")
I("the third one from the front the green one pick that up",
  pick(O("object", "green"), af=[("frontmost", 3)]),
  scene=S(*col("block", 5, colors=["green", "red", "green", "green", "green"]), cam=False), out=["block_4"],
  note="green from the robot's front: 1, 3, 4; a colour-blind rank would give block_3 (red)")
I("okay get me the second spoon from the left and put it in the cup",
  put(O("spoon"), in_(O("cup")), af=[("leftmost", 2)]),
  scene=S(*row("spoon", 3, x=0.4), o("cup_1", 0.65, 0.0)), out=["spoon_2", "cup_1"],
  note="three in a row: the second from either side is the middle one, so the frames agree")

sec(H, "ordinal", "elderly")
I("Would you kindly fetch me the second teacup from the left", pick(O("teacup"), af=[("leftmost", 2)]),
  scene=S(*row("teacup", 3)), out=["teacup_2"], note="of three, the second from the left is the middle in every frame")
I("I'd like the third of those jam jars, counting from my left",
  pick(O("jam jar"), af=[("leftmost", 3)], cue="user"),
  scene=S(*row("jam jar", 4)), out=["jam-jar_2"],
  note="my left = the user's across the table (-y first): 4, 3, 2; 'of those' adds no count")
I("The second biscuit tin from the front, if you please", pick(O("biscuit tin"), af=[("frontmost", 2)]))
I("Be a love and pass me the last cup on the right", pick(O("cup"), af=["rightmost"]),
  scene=S(*row("cup", 3), cam=False), out=["cup_3"],
  note="'the last ... on the right' = the rightmost, like 'the first ... on the left'; 'be a love' is politeness")

sec(H, "ordinal", "warehouse")
I("grab the 3rd tote from the left", pick(O("tote"), af=[("leftmost", 3)]),
  scene=S(*row("tote", 4), cam=False), out=["tote_3"],
  note="robot frame only (no camera); totes from +y: 1, 2, 3")
I("pick the second carton from the back", pick(O("carton"), af=[("backmost", 2)]),
  scene=S(*col("carton", 4), cam=False), out=["carton_3"], note="robot frame: back = large x: 4, 3")
I("take the last bin in the row", pick(O("bin"), af=["last"], un=["row"]),
  scene=S(*row("bin", 3), cam=False), out=["defer"], note="'row' has no slot: unparsed words never execute")
I("move the second tote from the right onto the pallet",
  put(O("tote"), on(O("pallet")), af=[("rightmost", 2)]),
  scene=S(*row("tote", 4, x=0.4, dy=-0.15), o("pallet_1", 0.7, 0.0, size=(0.3, 0.3, 0.03), receptacle=True),
          cam=False), out=["tote_3", "pallet_1"], note="totes at y .3 .15 0 -.15: second from the right = tote_3")
I("second box from the left on the top row", pick(O("box"), af=[("leftmost", 2)], un=["top row"]),
  note="'on the top row' has no slot")

sec(H, "ordinal", "second-language")
I("Take cup second from left.", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 3)), out=["cup_2"], note="article drops; of three the second is the middle in both frames")
I("Please give me the bowl which is third from right.", pick(O("bowl"), af=[("rightmost", 3)]),
  scene=S(*row("bowl", 4), cam=False), out=["bowl_2"],
  note="robot frame only; from the robot's right: 4, 3, 2")
I("From left the second apple, take it please.", pick(O("apple"), af=[("leftmost", 2)]),
  scene=S(*row("apple", 4)), out=["defer"],
  note="no cue: robot gives apple_2, the camera (across) gives apple_3")
I("The first glass on the right, this one I want.", pick(O("glass"), af=["rightmost"]),
  note="fronted object, 'I want' = pick")

sec(H, "ordinal", "lab-tech")
I("grab the second beaker from the left on the bench", pick(O("beaker"), on(O("bench")), af=[("leftmost", 2)]))
I("pass me the third test tube from the right", pick(O("test tube"), af=[("rightmost", 3)]),
  scene=S(*row("test tube", 5, y0=0.12, dy=-0.06, size=(0.02, 0.02, 0.12)), cam=False), out=["test-tube_3"],
  note="robot frame only; from the right: 5, 4, 3")
I("hand me the first flask on the left", pick(O("flask"), af=["leftmost"]),
  scene=S(*row("flask", 3), cam=False), out=["flask_1"],
  note="'the first ... on the left' = leftmost; robot frame only")
I("the second pipette from your left goes in the rack",
  put(O("pipette"), in_(O("rack")), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("pipette", 4, x=0.4, dy=-0.1, size=(0.15, 0.01, 0.01)), o("rack_1", 0.65, -0.2)),
  out=["pipette_2", "rack_1"], note="'goes in' = put in; 'your left' = robot frame")

sec(H, "ordinal", "kitchen")
I("grab the second ramekin from the right for the custard", pick(O("ramekin"), af=[("rightmost", 2)], un=["custard"]),
  scene=S(*row("ramekin", 3)), out=["defer"], note="the purpose 'for the custard' has no slot")
I("take the third egg from the left out of the carton", pick(O("egg"), in_(O("carton")), af=[("leftmost", 3)]))
I("the fourth onion from the right, toss it in the pot", put(O("onion"), in_(O("pot")), af=[("rightmost", 4)]),
  scene=S(*row("onion", 5, x=0.4, dy=-0.12, size=(0.07, 0.07, 0.07)), o("pot_1", 0.68, 0.0), cam=False),
  out=["onion_2", "pot_1"], note="'toss it in' = drop it in; from the right: 5, 4, 3, 2")

sec(H, "ordinal", "crowd")
I("the second mug from the robot's right, the blue one",
  pick(O("mug", "blue"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("mug", 4, colors=["blue", "blue", "red", "blue"])), out=["mug_2"],
  note="blue mugs from the robot's right: 4, 2, 1")
I("pick up the second green block from the left", pick(O("block", "green"), af=[("leftmost", 2)]),
  scene=S(*row("block", 5, dy=-0.13, colors=["green", "yellow", "green", "green", "yellow"]), cam=False),
  out=["block_3"], note="green blocks from the robot's left: 1, 3, 4; the second block overall is yellow")
I("pick up the second green block from the left", pick(O("block", "green"), af=[("leftmost", 2)]),
  scene=S(*row("block", 5, dy=-0.13, colors=["green", "green", "yellow", "green", "green"])),
  out=["defer"], note="camera across: green from the robot's left 1, 2, 4, 5 (block_2), from the camera's 5, 4 (block_4)")
I("the third red bowl counting from the front", pick(O("bowl", "red"), af=[("frontmost", 3)]),
  scene=S(*col("bowl", 5, x0=0.28, dx=0.11, colors=["red", "red", "white", "red", "red"], size=(0.1, 0.1, 0.05)), cam=False), out=["bowl_4"],
  note="red bowls from the robot's front: 1, 2, 4, 5")

# --------------------------------------------------------------- superlatives
sec(H, "superlative", "asr")
I("grab the blue block that's closest to you", pick(O("block", "blue"), af=["frontmost"], cue="robot"),
  scene=S(o("block_1", 0.3, 0.0, "red"), o("block_2", 0.42, 0.15, "blue"), o("block_3", 0.58, -0.1, "blue")),
  out=["block_2"], note="the red block is nearer but not blue")
I("get the small uh the smallest red cup", pick(O("cup", "red"), af=["smallest"]),
  scene=S(o("cup_1", 0.45, 0.2, "red", size=(0.09, 0.09, 0.11)), o("cup_2", 0.45, 0.0, "red", size=(0.07, 0.07, 0.08)),
          o("cup_3", 0.45, -0.2, "blue", size=(0.05, 0.05, 0.06))), out=["cup_2"],
  note="self-correction; the blue cup is smaller but not red")
I("take the apple thats farthest from the bowl", pick(O("apple"), farthest(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.3), o("apple_1", 0.5, 0.15), o("apple_2", 0.45, -0.05), o("apple_3", 0.55, -0.3)),
  out=["apple_3"],
  note="'thats' = that's; distances to the bowl .15, .35, .6")
I("pick up the biggest tomato", pick(O("tomato"), af=["largest"]),
  scene=S(o("tomato_1", 0.45, 0.15, size=(0.06, 0.06, 0.05)), o("tomato_2", 0.45, -0.05, size=(0.09, 0.09, 0.08)),
          o("apple_1", 0.45, -0.25, size=(0.1, 0.1, 0.1))), out=["tomato_2"], note="the apple is bigger but not a tomato")

sec(H, "superlative", "elderly")
I("Could you hand me the largest of the saucepans, please", pick(O("saucepan"), af=["largest"]),
  scene=S(o("saucepan_1", 0.45, 0.2, size=(0.16, 0.16, 0.09)), o("saucepan_2", 0.5, -0.15, size=(0.22, 0.22, 0.12))),
  out=["saucepan_2"], note="'of the saucepans' adds no count")
I("the little jug nearest to me", pick(O("jug", s="small"), af=["frontmost"], cue="user"),
  scene=S(o("jug_1", 0.35, 0.1, size_attr="small"), o("jug_2", 0.55, -0.1, size_attr="small"),
          o("jug_3", 0.7, 0.15, size_attr="large")), out=["jug_2"],
  note="'little' -> small; me = across the table: the small jug nearest the user is the farther one from the robot")
I("I want the tallest of the vases, dear", pick(O("vase"), af=["tallest"]),
  scene=S(o("vase_1", 0.5, 0.2, size=(0.1, 0.1, 0.3)), o("vase_2", 0.5, -0.1, size=(0.12, 0.12, 0.22))),
  out=["vase_1"], note="'I want' = pick; the vocative 'dear' is politeness")

sec(H, "superlative", "teen-chat")
I("grab the tallest bottle pls", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.5, 0.2, size=(0.07, 0.07, 0.18)), o("bottle_2", 0.5, 0.0, size=(0.07, 0.07, 0.26)),
          o("bottle_3", 0.5, -0.2, size=(0.07, 0.07, 0.21))), out=["bottle_2"],
  note="heights .18, .26, .21")
I("get the can closest 2 the plate", pick(O("can"), closest(O("plate"))),
  scene=S(o("plate_1", 0.5, -0.2), o("can_1", 0.5, 0.25), o("can_2", 0.45, -0.02), o("cup_1", 0.55, -0.35)),
  out=["can_2"], note="'2' = to; the cup is closer but not a can")
I("get the red 1 nearest u", pick(O("object", "red"), af=["frontmost"], cue="robot"),
  scene=S(o("block_1", 0.28, 0.0, "blue"), o("ball_1", 0.38, 0.15, "red"), o("cup_1", 0.6, -0.1, "red")),
  out=["ball_1"], note="'1' = one: no noun, category object; 'nearest u' = nearest you: robot")
I("smallest bowl plz", pick(O("bowl"), af=["smallest"]),
  scene=S(o("bowl_1", 0.45, 0.2, size=(0.15, 0.15, 0.07)), o("bowl_2", 0.45, -0.15, size=(0.1, 0.1, 0.05))),
  out=["bowl_2"], note="a bare phrase is a pick")

sec(H, "superlative", "warehouse")
I("grab the heaviest box", pick(O("box"), un=["heaviest"]),
  scene=S(o("box_1", 0.45, 0.15), o("box_2", 0.45, -0.15)), out=["defer"], note="weight has no attribute key")
I("take the tote farthest from the door", pick(O("tote"), farthest(O("door"))),
  scene=S(o("tote_1", 0.4, 0.2), o("tote_2", 0.6, -0.2)), out=["defer"], note="no door in the scene: missing anchor")
I("pick up the smallest carton on the shelf", pick(O("carton"), on(O("shelf")), af=["smallest"]),
  scene=S(o("shelf_1", 0.6, 0.1, size=(0.3, 0.5, 0.2), receptacle=True, graspable=False),
          o("carton_1", 0.6, 0.25, z=0.25, size=(0.12, 0.1, 0.1)), o("carton_2", 0.6, -0.05, z=0.24, size=(0.08, 0.08, 0.08)),
          o("carton_3", 0.35, -0.25, size=(0.05, 0.05, 0.05))), out=["carton_2"],
  note="carton_3 is the smallest overall but lies on the table, not on the shelf")
I("the box closest to the pallet, grab it", pick(O("box"), closest(O("pallet"))),
  scene=S(o("pallet_1", 0.6, -0.25, size=(0.3, 0.3, 0.03), receptacle=True), o("box_1", 0.4, 0.25),
          o("box_2", 0.5, 0.0), o("tote_1", 0.62, -0.06)), out=["box_2"],
  note="the tote is nearer the pallet but is not a box; box_2 .27 m vs box_1 .54 m")

sec(H, "superlative", "second-language")
I("Give me the most big bowl.", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.45, 0.2, size=(0.12, 0.12, 0.06)), o("bowl_2", 0.45, 0.0, size=(0.17, 0.17, 0.08)),
          o("bowl_3", 0.45, -0.2, size=(0.1, 0.1, 0.05))), out=["bowl_2"], note="'most big' = biggest")
I("Take the cup most near to the plate.", pick(O("cup"), closest(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.3), o("cup_1", 0.5, 0.12), o("cup_2", 0.5, -0.2)), out=["cup_1"],
  note="'most near' = closest; cup_1 .18 m, cup_2 .5 m")
I("Bring me banana most far from you.", pick(O("banana"), af=["backmost"], cue="robot"),
  scene=S(*col("banana", 3, dx=0.2)), out=["banana_3"], note="'most far from you' = farthest from the robot")

sec(H, "superlative", "lab-tech")
I("grab the pipette closest to the rack", pick(O("pipette"), closest(O("rack"))),
  scene=S(o("rack_1", 0.55, 0.25), o("pipette_1", 0.45, 0.12, size=(0.15, 0.01, 0.01)),
          o("pipette_2", 0.45, -0.2, size=(0.15, 0.01, 0.01))), out=["pipette_1"],
  note="pipette_1 .16 m from the rack, pipette_2 .46 m")
I("get the screwdriver farthest from you", pick(O("screwdriver"), af=["backmost"], cue="robot"),
  scene=S(*col("screwdriver", 3, x0=0.35, dx=0.14, size=(0.03, 0.18, 0.03))), out=["screwdriver_3"],
  note="'farthest from you' = backmost in the robot frame")
I("hand me the smallest wrench", pick(O("wrench"), af=["smallest"]),
  scene=S(o("wrench_1", 0.4, 0.1, size=(0.2, 0.05, 0.02)), o("wrench_2", 0.5, -0.1, size=(0.12, 0.03, 0.01)),
          o("screwdriver_1", 0.45, 0.3, size=(0.1, 0.02, 0.02))), out=["wrench_2"],
  note="the screwdriver is smaller but is not a wrench")

sec(H, "superlative", "kitchen")
I("hand me the biggest of the mixing bowls", pick(O("mixing bowl"), af=["largest"]),
  scene=S(o("mixing-bowl_1", 0.42, 0.2, size=(0.2, 0.2, 0.1)), o("mixing-bowl_2", 0.4, -0.12, size=(0.26, 0.26, 0.12)),
          o("bowl_1", 0.7, -0.1, size=(0.3, 0.3, 0.12))), out=["mixing-bowl_2"],
  note="the plain bowl is bigger, but it is not a mixing bowl")
I("grab the onion closest to the cutting board", pick(O("onion"), closest(O("cutting board"))),
  scene=S(o("cutting-board_1", 0.5, -0.2, size=(0.3, 0.2, 0.02), receptacle=True), o("onion_1", 0.5, 0.25),
          o("onion_2", 0.45, 0.02), o("garlic_1", 0.55, -0.05)), out=["onion_2"],
  note="the garlic is nearer but not an onion; onion_2 .23 m, onion_1 .45 m")

sec(H, "superlative", "crowd")
I("pick the leftmost of the two orange cups", pick(O("cup", "orange"), af=["leftmost"]),
  scene=S(o("cup_1", 0.45, 0.25, "white"), o("cup_2", 0.45, 0.05, "orange"), o("cup_3", 0.45, -0.2, "orange")),
  out=["defer"], note="'of the two' adds no count; robot: cup_2, camera: cup_3")
I("the red apple nearest the robot", pick(O("apple", "red"), af=["frontmost"], cue="robot"),
  scene=S(o("apple_1", 0.3, 0.0, "green"), o("apple_2", 0.45, 0.2, "red"), o("apple_3", 0.6, -0.1, "red")),
  out=["apple_2"],
  note="the green apple is nearest, but not red")

# --------------------------------------------------------------- middle
sec(H, "middle", "asr")
I("grab the middle one uh the middle bottle", pick(O("bottle"), af=["middle"]),
  scene=S(*row("bottle", 3)), out=["bottle_2"], note="self-repair: the noun replaces 'one'")
I("put the middle apple on the plate please", put(O("apple"), on(O("plate")), af=["middle"]),
  scene=S(*row("apple", 3, x=0.4), o("plate_1", 0.68, 0.0)), out=["apple_2", "plate_1"],
  note="three apples in a row: the middle one in any frame")

sec(H, "middle", "elderly")
I("I'd like the blue cup in the middle please", pick(O("cup", "blue"), af=["middle"]),
  scene=S(*row("cup", 5, dy=-0.15, colors=["blue", "blue", "red", "red", "blue"])), out=["cup_2"],
  note="blue cups at y .3 .15 -.3: the middle blue is cup_2; the middle cup overall is red")
I("The middle one of the three candles, please", pick(O("candle"), af=["middle"]),
  scene=S(*row("candle", 3)), out=["candle_2"], note="'of the three' adds no count")

sec(H, "middle", "warehouse")
I("take the middle tote", pick(O("tote"), af=["middle"]), scene=S(*row("tote", 3)), out=["tote_2"],
  note="three in a row: tote_2")
I("the middle box goes on the cart", put(O("box"), on(O("cart")), af=["middle"]),
  scene=S(o("box_1", 0.35, 0.0), o("box_2", 0.5, 0.2), o("box_3", 0.65, -0.05),
          o("cart_1", 0.5, -0.35, size=(0.3, 0.2, 0.05), receptacle=True)), out=["defer"],
  note="x order 1,2,3 (middle box_2); y order 3,1,2 (middle box_1): comparable spreads, axis unclear")

sec(H, "middle", "second-language")
I("Put middle cup on the plate.", put(O("cup"), on(O("plate")), af=["middle"]),
  scene=S(*row("cup", 3, x=0.4), o("plate_1", 0.68, 0.1)), out=["cup_2", "plate_1"],
  note="article drop; three cups in a row: cup_2")
I("The cup of the middle, the white, take it.", pick(O("cup", "white"), af=["middle"]),
  scene=S(*row("cup", 4, dy=-0.15, colors=["white", "white", "black", "white"])), out=["cup_2"],
  note="'the cup of the middle' = the middle cup; white cups at y .3 .15 -.15: middle cup_2")

sec(H, "middle", "lab-tech")
I("grab the middle beaker of the three", pick(O("beaker"), af=["middle"]),
  scene=S(*row("beaker", 3)), out=["beaker_2"],
  note="'of the three' adds no count; three in a row")
I("the middle clamp, hand it over", pick(O("clamp"), af=["middle"]),
  scene=S(*row("clamp", 3, dy=-0.12)), out=["clamp_2"], note="handing over is the pick itself")

sec(H, "middle", "kitchen")
I("put the middle egg in the pan", put(O("egg"), in_(O("pan")), af=["middle"]),
  scene=S(*row("egg", 3, x=0.4, dy=-0.1, size=(0.05, 0.05, 0.06)), o("pan_1", 0.68, 0.0, size=(0.25, 0.25, 0.05))),
  out=["egg_2", "pan_1"],
  note="three eggs in a row: egg_2; a pan is a container: in")

sec(H, "middle", "teen-chat")
I("middle bowl pls", pick(O("bowl"), af=["middle"]),
  scene=S(o("bowl_1", 0.35, 0.0), o("bowl_2", 0.5, 0.2), o("bowl_3", 0.65, -0.05)), out=["defer"],
  note="x middle = bowl_2, y middle = bowl_1, spreads comparable")
I("grab the middle 1", pick(O("object"), af=["middle"]),
  scene=S(o("cup_1", 0.5, 0.25), o("can_1", 0.5, 0.0), o("ball_1", 0.5, -0.25)), out=["can_1"],
  note="no noun: any object; the middle of three in a row")

sec(H, "middle", "crowd")
I("the green mug in the middle of the row", pick(O("mug", "green"), af=["middle"], un=["row"]),
  note="'row' has no slot")
I("pick the center plate", pick(O("plate"), af=["center"]))
