"""Heldout5 split (session 5's second fresh split, untouched), part D: the crowd-2 voice
(crowd-worker referring descriptions written to tell one of several duplicates apart on
a table photo: colour, position, neighbours, counts; sometimes clumsy or over-specified;
as a command or a bare phrase).

Author F7 (ids 101-199 of every class; parts A-C by F6 use 001-099). Written without
running the parser, the grounder or any bench, without reading the parser's source, its
tests, any corpus jsonl or another items file's sentences: every expected program comes
from the schema's meaning (refguard/language/query.py, interfaces.md) and
data/corpus/README.md's conventions. Scene frames as in kit.py: robot left = +y, front =
nearer the robot (small x); the standard camera and the user stand across the table (their
left = -y, their front = large x). With no cue, the robot frame and (when a camera or user
is in the scene) the across frame both stand, so a rank that differs between them defers.

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- Emoji and emoticons (":)", "👍", "🙏", "xx") and the text-message sign-offs "thx", "ty",
  "pls", "plz", "k", "ok" are politeness / fillers, consumed; "rn" (right now), "asap" are
  fillers too. Chat spellings corrected like typos: "teh" = the, "nxt 2" = next to, "frm" =
  from, "lft" = left, "rite" = right, "b4" = before, "w" = with (as "w/"), "bc" = because.
- A crowd description's hedge about the photo ("in the picture", "in the photo", "in the
  image", "that you can see") is a framing remark, consumed like a request frame; a
  photo-position word is read as the scene position it names ("on the left of the picture"
  = on the left, no cue: the photo is the camera's view, but crowd workers do not say so,
  so the frame stays latent unless "in the picture" is said with a side: that sets the
  camera cue -- "the leftmost cup in the picture" -> leftmost, cue camera).
- "the one of the N X" / "out of the N X" restates the number of candidates: no count
  (as README's "of the three").
- A clumsy restated head ("the mug, the white mug") is one phrase with the union of its
  modifiers.
- A destination given with a non-native or misrecognised preposition ("at the tray",
  "inside of the bowl", "in to the box", "on to the plate") is read by the landmark's kind
  like README's "to Y": at / on to a support = on, inside of / in to a container = in.
- A formal request frame ("I would ask that you", "it is requested that the robot",
  "the task consists of", "the objective is to", "please proceed to") is consumed like
  README's indirect requests; "the aforementioned X" = the X; "respectively" pairs the
  objects with the destinations in order.
- Benchmark scene labels ("KITCHEN_SCENE3:", "Task:", "Episode 12 --", "[bridge]") are
  formatting, consumed like a manual's step label.
- A destination shared by coordinated objects ("put the X and the Y in the basket") is
  repeated as the same phrase on each place (the parser expands coordination into
  pick / place pairs, docs/grounding.md); only an explicit "too" / "as well" / "it" names
  the previous destination.
- "the same X as before" and other references to an earlier episode are not representable
  in one program: reported.
- Formal relation wording ("situated to the left of", "located in", "positioned on", "that
  lies between") is the relation itself, consumed like "that is"; "quadrant" of the work
  surface = its corner region; "upon" = on, "within" = in, "adjacent to" = next_to.
- "do the same with the Y" after a put repeats the put for Y with the previous destination
  (like "the Y too"); "having grasped the X, deposit it ..." = pick X, place it.
- "each of the X" = count all (like README's "every X").
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout5"
C2 = "crowd-2"

# --------------------------------------------------------------- ordinals
sec(H, "ordinal", C2, first=101)
I("the second mug from the left, the white one", pick(O("mug", c="white"), af=[("leftmost", 2)]),
  scene=S(*row("mug", 4, colors=["white"] * 4), cam=False), out=["mug_2"],
  note="all four white; robot frame only (no camera): from +y the second is mug_2")
I("third cup counting from the right", pick(O("cup"), af=[("rightmost", 3)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_2"], note="robot only: from the right 4, 3, 2")
I("2nd bottle from the right side", pick(O("bottle"), af=[("rightmost", 2)]),
  scene=S(*row("bottle", 3)), out=["bottle_2"],
  note="camera across, no cue: the second of three is bottle_2 from either side, so both frames agree")
I("the first can on the left", pick(O("can"), af=["leftmost"]),
  scene=S(*row("can", 3)), out=["defer"], note="no cue, camera across: robot gives can_1, the camera can_3")
I("bowl 3rd from the front", pick(O("bowl"), af=[("frontmost", 3)]),
  scene=S(*col("bowl", 4, x0=0.25, dx=0.16), cam=False), out=["bowl_3"], note="robot front = small x: 1, 2, 3")
I("second apple from my left", pick(O("apple"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("apple", 4), user=True), out=["apple_3"],
  note="user across the table: user left = -y, so apple_4 then apple_3")
I("the last glass on the right", pick(O("glass"), af=["rightmost"]),
  scene=S(*row("glass", 3), cam=False), out=["glass_3"], note="'the last ... on the right' = rightmost; robot only")
I("the green block thats second from the left in the picture", pick(O("block", c="green"), af=[("leftmost", 2)], cue="camera"),
  scene=S(*row("block", 4, colors=["green", "green", "red", "green"])), out=["block_2"],
  note="'in the picture' with a side = camera cue; camera left = -y: green blocks from -y are block_4, block_2, block_1")

# --------------------------------------------------------------- superlatives
sec(H, "superlative", C2, first=101)
I("the biggest of the three bowls", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.45, 0.25, size=(0.12, 0.12, 0.05)), o("bowl_2", 0.45, 0.0, size=(0.2, 0.2, 0.08)),
          o("bowl_3", 0.45, -0.25, size=(0.15, 0.15, 0.06))), out=["bowl_2"],
  note="'of the three' is no count; bowl_2 is clearly the largest")
I("smallest red block", pick(O("block", c="red"), af=["smallest"]),
  scene=S(o("block_1", 0.45, 0.2, "red", size=(0.06, 0.06, 0.06)), o("block_2", 0.45, 0.0, "red", size=(0.035, 0.035, 0.035)),
          o("block_3", 0.45, -0.2, "green", size=(0.02, 0.02, 0.02))), out=["block_2"],
  note="the green block is smaller but not red; of the red ones block_2")
I("the mug that is closest to the kettle", pick(O("mug"), closest(O("kettle"))),
  scene=S(o("kettle_1", 0.5, -0.3, size=(0.16, 0.16, 0.2)), o("mug_1", 0.5, -0.1), o("mug_2", 0.5, 0.25)),
  out=["mug_1"], note="distances to the kettle .2 vs .55")
I("the tallest bottle out of the four", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.3, size=(0.07, 0.07, 0.2)), o("bottle_2", 0.45, 0.1, size=(0.07, 0.07, 0.3)),
          o("bottle_3", 0.45, -0.1, size=(0.07, 0.07, 0.15)), o("bottle_4", 0.45, -0.3, size=(0.07, 0.07, 0.22))),
  out=["bottle_2"], note="'out of the four' no count; heights .20 .30 .15 .22")
I("the can furthest away from the plate", pick(O("can"), farthest(O("plate"))),
  scene=S(o("plate_1", 0.45, 0.3), o("can_1", 0.45, 0.1), o("can_2", 0.5, -0.3)), out=["can_2"],
  note="'furthest away from' = farthest_from; .2 vs .6")
I("second biggest box", pick(O("box"), af=[("largest", 2)]),
  scene=S(o("box_1", 0.45, 0.3, size=(0.2, 0.15, 0.15)), o("box_2", 0.45, 0.05, size=(0.1, 0.08, 0.08)),
          o("box_3", 0.45, -0.25, size=(0.15, 0.12, 0.12))), out=["box_3"], note="volumes .0045 .00064 .0022: box_3 second")
I("the shortest of the candles", pick(O("candle"), af=["shortest"]),
  scene=S(o("candle_1", 0.45, 0.2, size=(0.05, 0.05, 0.2)), o("candle_2", 0.45, 0.0, size=(0.05, 0.05, 0.08)),
          o("candle_3", 0.45, -0.2, size=(0.05, 0.05, 0.14))), out=["candle_2"], note="heights .20 .08 .14")
I("the lemon nearest to the blue bowl", pick(O("lemon"), closest(O("bowl", c="blue"))),
  scene=S(o("bowl_1", 0.5, 0.3, "blue"), o("bowl_2", 0.5, -0.3, "white"), o("lemon_1", 0.5, 0.12),
          o("lemon_2", 0.5, -0.12)), out=["lemon_1"],
  note="the white bowl is as near lemon_2 as the blue one is to lemon_1: only the blue bowl counts")

# --------------------------------------------------------------- middle
sec(H, "middle", C2, first=101)
I("the middle cup of the three", pick(O("cup"), af=["middle"]),
  scene=S(*row("cup", 3)), out=["cup_2"], note="middle of a row of three: the same in every frame")
I("middle jar please", pick(O("jar"), af=["middle"]),
  scene=S(*row("jar", 3, dy=-0.15)), out=["jar_2"], note="middle of three; politeness")
I("middle one of the 5 markers", pick(O("marker"), af=["middle"]),
  scene=S(*row("marker", 5, dy=-0.1)), out=["marker_3"], note="'of the 5' no count; five in a row, the third is the middle")
I("the center bowl", pick(O("bowl"), af=["center"]),
  scene=S(*row("bowl", 3)), out=["bowl_2"], note="'the center X' = center (frame-free)")
I("the middle orange, the one between the other two", pick(O("orange"), af=["middle"]),
  scene=S(*row("orange", 3, dy=-0.15)), out=["orange_2"],
  note="the apposition restates the middle; 'between the other two' is the middle, no new anchor (label: middle only)")
I("the yellow mug in the middle of the row", pick(O("mug", c="yellow"), af=["middle"]),
  scene=S(*row("mug", 4, dy=-0.15, colors=["yellow", "yellow", "yellow", "red"])), out=["mug_2"],
  note="'in the middle of the row' = middle; of the three yellow mugs mug_2 is in the middle")

# --------------------------------------------------------------- negation
sec(H, "negation", C2, first=101)
I("the cup that is not on the tray", pick(O("cup"), on(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.45, 0.2), o("cup_1", 0.45, 0.2, z=0.08), o("cup_2", 0.45, -0.2)), out=["cup_2"],
  note="cup_1 stands on the tray (bottom .03 = tray top)")
I("apple not in the bowl", pick(O("apple"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.45, 0.2), o("apple_1", 0.45, 0.2, z=0.045), o("apple_2", 0.45, -0.2)), out=["apple_2"],
  note="apple_1 sits inside the bowl (bottom .005)")
I("the spoon that isnt next to the plate", pick(O("spoon"), nxt(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.45, 0.2), o("spoon_1", 0.45, 0.05), o("spoon_2", 0.45, -0.3)), out=["spoon_2"],
  note="'isnt' = isn't; spoon_1 lies 3.5 cm from the plate's edge, spoon_2 far away")
I("the marker that's not left of the notebook", pick(O("marker"), left(O("notebook"), neg=True)),
  scene=S(o("notebook_1", 0.45, 0.0, size=(0.2, 0.15, 0.02)), o("marker_1", 0.45, 0.2), o("marker_2", 0.45, -0.2),
          cam=False), out=["marker_2"], note="robot only: marker_1 (+y) is left of the notebook")
I("the banana thats not on a plate", pick(O("banana"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.45, 0.25), o("banana_1", 0.45, 0.25, z=0.04), o("banana_2", 0.45, -0.15)), out=["banana_2"],
  note="banana_1 lies on the only plate")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", C2, first=101)
I("any mug except the blue one", pick(O("mug", ex=[X(c="blue")])),
  scene=S(o("mug_1", 0.45, 0.2, "blue"), o("mug_2", 0.45, -0.2, "white")), out=["mug_2"],
  note="one mug left once the blue is excluded")
I("the bowl, not the green one", pick(O("bowl", ex=[X(c="green")])),
  scene=S(o("bowl_1", 0.45, 0.2, "green"), o("bowl_2", 0.45, -0.2, "orange")), out=["bowl_2"], note="exclusion by colour")
I("move all blocks except the yellow ones into the bin",
  put(O("block", n="all", ex=[X(c="yellow")]), in_(O("bin"))),
  scene=S(o("block_1", 0.4, 0.25, "red"), o("block_2", 0.4, 0.05, "yellow"), o("block_3", 0.4, -0.15, "red"),
          o("bin_1", 0.6, -0.3, size=(0.25, 0.25, 0.2), receptacle=True)),
  out=[["block_1", "block_3"], "bin_1", ["block_1", "block_3"], "bin_1"],
  note="the two red blocks go one after the other; the yellow one stays")
I("the fork but not the plastic one", pick(O("fork", ex=[X(m="plastic")])),
  scene=S(o("fork_1", 0.45, 0.2, material="plastic"), o("fork_2", 0.45, -0.2, material="metal")), out=["fork_2"],
  note="material exclusion")
I("the red cup that is not the small one", pick(O("cup", c="red", ex=[X(s="small")])),
  scene=S(o("cup_1", 0.45, 0.25, "red", size_attr="small", size=(0.06, 0.06, 0.07)),
          o("cup_2", 0.45, 0.0, "red", size_attr="large", size=(0.1, 0.1, 0.13)), o("cup_3", 0.45, -0.25, "blue")),
  out=["cup_2"], note="detector size words: cup_1 small, cup_2 large")

# --------------------------------------------------------------- other
sec(H, "other", C2, first=101)
I("set the green mug on the tray, then the other mug goes in the sink",
  put(O("mug", c="green"), on(O("tray"))), put(O("mug", other=True), in_(O("sink"))),
  scene=S(o("mug_1", 0.4, 0.25, "green"), o("mug_2", 0.4, 0.0, "white"), o("tray_1", 0.6, 0.3),
          o("sink_1", 0.55, -0.3, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["mug_1", "tray_1", "mug_2", "sink_1"], note="'X goes in Y' = put; 'the other mug' = not the green one just moved")
I("take one of the two apples and put it in the bowl, then put the other apple on the plate",
  put(O("apple"), in_(O("bowl"))), put(O("apple", other=True), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.25), o("apple_2", 0.4, 0.05), o("bowl_1", 0.6, -0.1), o("plate_1", 0.6, -0.35)),
  out=["defer"],
  note="'one of the two' = either apple, but the program has no 'any one of' marker, so grounding asks (as for "
  "heldout's 'one of the pears'; relabelled by the lead in session 5, the first label executed either)")
I("move the left bottle next to the box and the other bottle behind it",
  put(O("bottle"), nxt(O("box")), af=["leftmost"]), put(O("bottle", other=True), behind(DEST)),
  scene=S(o("bottle_1", 0.35, 0.25), o("bottle_2", 0.35, -0.05), o("box_1", 0.55, -0.3), cam=False),
  out=["bottle_1", "box_1", "bottle_2", "box_1"],
  note="robot only; 'behind it' right after a place = behind the previous destination")

# --------------------------------------------------------------- correction
sec(H, "correction", C2, first=101)
I("the blue bowl, no sorry the yellow one", pick(O("bowl", c="yellow")),
  scene=S(o("bowl_1", 0.45, 0.2, "blue"), o("bowl_2", 0.45, -0.2, "yellow")), out=["bowl_2"],
  note="self-correction: the later phrase replaces the retracted colour")
I("the fork on the left, wait, the one on the right", pick(O("fork"), af=["rightmost"]),
  scene=S(*row("fork", 2, dy=-0.3), cam=False), out=["fork_2"], note="correction replaces the side; robot only")
I("second cup from the left i mean third", pick(O("cup"), af=[("leftmost", 3)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_3"], note="the rank is corrected; robot only")

# --------------------------------------------------------------- attribute
sec(H, "attribute", C2, first=101)
I("the large green bowl", pick(O("bowl", c="green", s="large")),
  scene=S(o("bowl_1", 0.45, 0.25, "green", size_attr="large", size=(0.2, 0.2, 0.08)),
          o("bowl_2", 0.45, 0.0, "green", size_attr="small", size=(0.1, 0.1, 0.05)),
          o("bowl_3", 0.45, -0.25, "red", size_attr="large", size=(0.2, 0.2, 0.08))), out=["bowl_1"],
  note="colour and size word together single out bowl_1")
I("small white mug", pick(O("mug", c="white", s="small")),
  scene=S(o("mug_1", 0.45, 0.2, "white", size_attr="large", size=(0.11, 0.11, 0.12)),
          o("mug_2", 0.45, -0.2, "white", size_attr="small", size=(0.07, 0.07, 0.08))), out=["mug_2"],
  note="bare phrase = pick; size word")
I("the metal spoon", pick(O("spoon", m="metal")),
  scene=S(o("spoon_1", 0.45, 0.2, material="plastic"), o("spoon_2", 0.45, -0.2, material="metal")), out=["spoon_2"],
  note="material")
I("the cup thats purple", pick(O("cup", c="purple")),
  scene=S(o("cup_1", 0.45, 0.2, "purple"), o("cup_2", 0.45, 0.0, "pink"), o("cup_3", 0.45, -0.2, "blue")),
  out=["cup_1"], note="colour in a relative clause ('thats' = that's)")
I("the black mug, the one on the right in the photo", pick(O("mug", c="black"), af=["rightmost"], cue="camera"),
  scene=S(o("mug_1", 0.45, 0.25, "black"), o("mug_2", 0.45, 0.0, "white"), o("mug_3", 0.45, -0.25, "black")),
  out=["mug_1"], note="'in the photo' with a side = camera cue; camera right = robot left (+y): of the black mugs mug_1")
I("the glass bowl not the ceramic", pick(O("bowl", m="glass", ex=[X(m="ceramic")])),
  scene=S(o("bowl_1", 0.45, 0.2, material="ceramic"), o("bowl_2", 0.45, -0.2, material="glass")), out=["bowl_2"],
  note="material word 'glass' before a head noun; the exclusion restates it")

# --------------------------------------------------------------- comparative
sec(H, "comparative", C2, first=101)
I("bowl which is bigger than the plate", pick(O("bowl"), A("larger_than", O("plate"))),
  scene=S(o("plate_1", 0.45, 0.0, size=(0.16, 0.16, 0.02)), o("bowl_1", 0.45, 0.25, size=(0.2, 0.2, 0.09)),
          o("bowl_2", 0.45, -0.25, size=(0.09, 0.09, 0.04))), out=["bowl_1"],
  note="bowl_1 is larger than the plate in every extent; bowl_2 smaller")
I("the bottle taller than the vase", pick(O("bottle"), A("taller_than", O("vase"))),
  scene=S(o("vase_1", 0.45, 0.0, size=(0.1, 0.1, 0.2)), o("bottle_1", 0.45, 0.2, size=(0.07, 0.07, 0.3)),
          o("bottle_2", 0.45, -0.2, size=(0.07, 0.07, 0.12))), out=["bottle_1"], note="heights .30 vs vase .20 vs .12")
I("a box smaller than the book", pick(O("box"), A("smaller_than", O("book"))),
  scene=S(o("book_1", 0.45, 0.0), o("box_1", 0.45, 0.25, size=(0.3, 0.25, 0.2)), o("box_2", 0.45, -0.25, size=(0.08, 0.06, 0.03))),
  out=["box_2"], note="book .2x.14x.03; box_1 far bigger, box_2 smaller")
I("the mug shorter than the kettle", pick(O("mug"), A("shorter_than", O("kettle"))),
  scene=S(o("kettle_1", 0.45, 0.0, size=(0.16, 0.16, 0.14)), o("mug_1", 0.45, 0.25, size=(0.09, 0.09, 0.1)),
          o("mug_2", 0.45, -0.25, size=(0.12, 0.12, 0.22))), out=["mug_1"], note="heights .10 < .14 < .22")

# --------------------------------------------------------------- relation
sec(H, "relation", C2, first=101)
I("the apple next to the blue bowl", pick(O("apple"), nxt(O("bowl", c="blue"))),
  scene=S(o("bowl_1", 0.45, 0.25, "blue"), o("apple_1", 0.45, 0.12), o("apple_2", 0.45, -0.25),
          o("bowl_2", 0.45, -0.38, "red")), out=["apple_1"],
  note="apple_1 is 2.5 cm from the blue bowl; apple_2 is next to the red one")
I("cup between plate and bowl", pick(O("cup"), *between(O("plate"), O("bowl"))),
  scene=S(o("plate_1", 0.45, 0.3), o("cup_1", 0.45, 0.08), o("bowl_1", 0.45, -0.12), o("cup_2", 0.45, -0.35)),
  out=["cup_1"], note="cup_1 lies on the line between plate (y .3) and bowl (y -.12)")
I("the lemon in front of the mug", pick(O("lemon"), front(O("mug"))),
  scene=S(o("mug_1", 0.55, 0.1), o("lemon_1", 0.4, 0.1), o("lemon_2", 0.55, -0.2), cam=False), out=["lemon_1"],
  note="robot only: in front = nearer the robot (smaller x)")
I("the banana that's on the plate", pick(O("banana"), on(O("plate"))),
  scene=S(o("plate_1", 0.45, 0.2), o("banana_1", 0.45, 0.2, z=0.04), o("banana_2", 0.45, -0.2)), out=["banana_1"],
  note="banana_1 lies on the plate")
I("the marker near the laptop", pick(O("marker"), near(O("laptop"))),
  scene=S(o("laptop_1", 0.55, 0.25, size=(0.3, 0.22, 0.02)), o("marker_1", 0.3, 0.25), o("marker_2", 0.45, -0.3)),
  out=["marker_1"], note="marker_1 lies 3.5 cm in front of the laptop's edge, marker_2 far away")
I("the mug behind the kettle, the red one", pick(O("mug", c="red"), behind(O("kettle"))),
  scene=S(o("kettle_1", 0.4, 0.0, size=(0.16, 0.16, 0.2)), o("mug_1", 0.6, 0.0, "red"), o("mug_2", 0.4, 0.25, "red"),
          cam=False), out=["mug_1"], note="robot only: behind = farther from the robot; both mugs red")
I("the blue block on top of the green block", pick(O("block", c="blue"), on(O("block", c="green"))),
  scene=S(o("block_1", 0.45, 0.2, "green"), o("block_2", 0.45, 0.2, "blue", z=0.075), o("block_3", 0.45, -0.2, "blue")),
  out=["block_2"], note="'on top of' = on; block_2 is stacked on the green block")

# --------------------------------------------------------------- plain
sec(H, "plain", C2, first=101)
I("red apple", pick(O("apple", c="red")),
  scene=S(o("apple_1", 0.45, 0.2, "red"), o("apple_2", 0.45, -0.2, "green")), out=["apple_1"], note="bare phrase = pick")
I("the yellow banana", pick(O("banana", c="yellow")),
  scene=S(o("banana_1", 0.45, 0.2, "yellow"), o("banana_2", 0.45, -0.2, "green")), out=["banana_1"], note="bare phrase")
I("pick up that orange", pick(O("orange")),
  scene=S(o("orange_1", 0.45, 0.1), o("apple_1", 0.45, -0.2, "red")), out=["orange_1"], note="one orange")
I("grab the white plate", pick(O("plate", c="white")),
  scene=S(o("plate_1", 0.45, 0.25, "white"), o("plate_2", 0.45, -0.1, "blue")), out=["plate_1"], note="colour")
I("just the cup", pick(O("cup")),
  scene=S(o("cup_1", 0.45, 0.2), o("cup_2", 0.45, -0.2)), out=["defer"], note="two cups, nothing tells them apart")
I("pink sponge please", pick(O("sponge", c="pink")),
  scene=S(o("sponge_1", 0.45, 0.2, "pink"), o("sponge_2", 0.45, -0.2, "yellow")), out=["sponge_1"],
  note="'please' is politeness")

# --------------------------------------------------------------- multiword
sec(H, "multiword", C2, first=101)
I("the salt shaker next to the pepper shaker", pick(O("salt shaker"), nxt(O("pepper shaker"))),
  scene=S(o("salt-shaker_1", 0.45, 0.1), o("pepper-shaker_1", 0.45, 0.04), o("salt-shaker_2", 0.45, -0.3)),
  out=["salt-shaker_1"], note="shakers 4 cm wide, 2 cm apart")
I("the tennis ball on the left", pick(O("tennis ball"), af=["leftmost"]),
  scene=S(*row("tennis ball", 3, size=(0.07, 0.07, 0.07)), cam=False), out=["tennis-ball_1"], note="robot only")
I("water bottle, the blue one", pick(O("water bottle", c="blue")),
  scene=S(o("water-bottle_1", 0.45, 0.2, "blue", size=(0.07, 0.07, 0.24)), o("water-bottle_2", 0.45, -0.2, "clear", size=(0.07, 0.07, 0.24))),
  out=["water-bottle_1"], note="multi-word head with a colour")
I("the paper towel roll behind the cutting board", pick(O("paper towel roll"), behind(O("cutting board"))),
  scene=S(o("cutting-board_1", 0.4, 0.1, size=(0.3, 0.2, 0.02)), o("paper-towel-roll_1", 0.65, 0.1, size=(0.12, 0.12, 0.25)),
          o("paper-towel-roll_2", 0.4, -0.3, size=(0.12, 0.12, 0.25)), cam=False),
  out=["paper-towel-roll_1"], note="robot only; roll_1 stands 4 cm behind the board's back edge")

# --------------------------------------------------------------- unparsed (over-specified crowd descriptions)
sec(H, "unparsed", C2, first=101)
I("the mug with the handle pointing left", pick(O("mug"), un=["handle pointing left"]),
  scene=S(o("mug_1", 0.45, 0.2), o("mug_2", 0.45, -0.2)), out=["defer"],
  note="handle orientation cannot be carried: reported (README: 'with' is not part of the span)")
I("the grubby plate", pick(O("plate"), un=["grubby"]),
  scene=S(o("plate_1", 0.45, 0.25), o("plate_2", 0.45, -0.1)), out=["defer"], note="a state word with no attribute key")
I("the shiny spoon", pick(O("spoon"), un=["shiny"]),
  scene=S(o("spoon_1", 0.45, 0.2, material="metal"), o("spoon_2", 0.45, -0.2, material="metal")), out=["defer"],
  note="a surface look, no attribute key: reported")
I("cup with a sticker on it", pick(O("cup"), un=["sticker on it"]),
  scene=S(o("cup_1", 0.45, 0.2), o("cup_2", 0.45, -0.2)), out=["defer"], note="like README's 'straw in it'")
I("the book that is open", pick(O("book"), un=["open"]),
  scene=S(o("book_1", 0.45, 0.2), o("book_2", 0.45, -0.15)), out=["defer"],
  note="'open' here is a state, not the unsupported verb; 'that is' are function words")
I("the banana with brown spots", pick(O("banana"), un=["brown spots"]),
  scene=S(o("banana_1", 0.45, 0.2, "yellow"), o("banana_2", 0.45, -0.2, "yellow")), out=["defer"],
  note="a colour of a part is reported with its noun (README), not an attribute")
I("the scratched fork on the right", pick(O("fork"), af=["rightmost"], un=["scratched"]),
  scene=S(*row("fork", 2, dy=-0.3), cam=False), out=["defer"], note="the side is carried, the state word is reported: clarify")

# --------------------------------------------------------------- deferrals: descriptions that do not single one out
sec(H, "attribute", C2, first=101)
I("the mug that is white", pick(O("mug", c="white")),
  scene=S(o("mug_1", 0.45, 0.25, "white"), o("mug_2", 0.45, 0.0, "white"), o("mug_3", 0.45, -0.25, "black")),
  out=["defer"], note="two white mugs, nothing else said")
sec(H, "relation", C2, first=101)
I("the apple near the plate", pick(O("apple"), near(O("plate"))),
  scene=S(o("plate_1", 0.45, 0.0), o("apple_1", 0.45, 0.15), o("apple_2", 0.45, -0.15), o("apple_3", 0.45, -0.4)),
  out=["defer"], note="apple_1 and apple_2 are both 1 cm from the plate's edge: a tie")
sec(H, "ordinal", C2, first=101)
I("second cup from the right", pick(O("cup"), af=[("rightmost", 2)]),
  scene=S(*row("cup", 4)), out=["defer"], note="no cue, camera across: robot gives cup_3, the camera cup_2")
sec(H, "superlative", C2, first=101)
I("the biggest bowl", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.45, 0.2, size=(0.16, 0.16, 0.07)), o("bowl_2", 0.45, -0.2, size=(0.16, 0.16, 0.07))),
  out=["defer"], note="near tie (an exact one): the two bowls have the same box")
sec(H, "negation", C2, first=101)
I("the mug that is not red", pick(O("mug", ex=[X(c="red")])),
  scene=S(o("mug_1", 0.45, 0.25, "red"), o("mug_2", 0.45, 0.0, "blue"), o("mug_3", 0.45, -0.25, "green")),
  out=["defer"], note="a negated attribute is an exclusion; two mugs remain")
I("the bottle that is not next to the box", pick(O("bottle"), nxt(O("box"), neg=True)),
  scene=S(o("box_1", 0.45, 0.0), o("bottle_1", 0.45, 0.1), o("bottle_2", 0.45, -0.3), o("bottle_3", 0.45, 0.35)),
  out=["defer"], note="bottle_1 is next to the box; bottle_2 and bottle_3 both are not")
sec(H, "middle", C2, first=101)
I("the middle glass", pick(O("glass"), af=["middle"]),
  scene=S(*row("glass", 4, dy=-0.15)), out=["defer"], note="four in a row: no single middle")
