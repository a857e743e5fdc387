"""Held-out split, part D: voices that neither dev nor test uses (a child / novice, an
instruction-manual voice, a nurse / caregiver, indirect requests, questions) and the
test-only voices (terse, non-native, formal) in new words.

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

sink = dict(size=(0.4, 0.3, 0.15), graspable=False, receptacle=True)
shelf = dict(size=(0.25, 0.5, 0.3), graspable=False, receptacle=True)

# --------------------------------------------------------------- a child / novice
sec("heldout", "attribute", "child")
I("can I have the red block please", pick(O("block", "red")),
  scene=S(o("block_1", 0.45, 0.15, "yellow"), o("block_2", 0.45, -0.15, "red")), out=["block_2"],
  note="'can I have' = hand it to me: a pick")
sec("heldout", "multiword", "child")
I("the big teddy bear, get it for me", pick(O("teddy bear", s="large")),
  scene=S(o("teddy-bear_1", 0.45, 0.15, size=(0.12, 0.1, 0.15), size_attr="small"),
          o("teddy-bear_2", 0.45, -0.15, size=(0.22, 0.18, 0.3), size_attr="large")), out=["teddy-bear_2"])
sec("heldout", "plain", "child")
I("put the duck in the bath", put(O("duck"), in_(O("bath"))),
  scene=S(o("duck_1", 0.4, 0.15, "yellow"), o("bath_1", 0.62, -0.15, size=(0.3, 0.22, 0.12), receptacle=True)),
  out=["duck_1", "bath_1"])
I("put the frog next to the duck", put(O("frog"), nxt(O("duck"))),
  scene=S(o("frog_1", 0.4, 0.2, "green"), o("duck_1", 0.55, -0.15, "yellow")), out=["frog_1", "duck_1"])
sec("heldout", "other", "child")
I("no not that one! the other one, the blue one", pick(O("object", "blue", other=True)),
  note="'not that one' points at an earlier referent (other); 'the blue one' = a blue object")
sec("heldout", "relation", "child")
I("i want the crayon thats next to the paper", pick(O("crayon"), nxt(O("paper"))),
  scene=S(o("paper_1", 0.5, 0.2, size=(0.21, 0.15, 0.005), receptacle=True), o("crayon_1", 0.5, 0.09, size=(0.09, 0.01, 0.01)),
          o("crayon_2", 0.4, -0.3, size=(0.09, 0.01, 0.01))), out=["crayon_1"],
  note="'i want the X' = a pick; crayon_1 is 3 cm from the paper's edge")
sec("heldout", "superlative", "child")
I("the littlest car", pick(O("car"), af=["smallest"]),
  scene=S(o("car_1", 0.45, 0.2, size=(0.1, 0.05, 0.04)), o("car_2", 0.45, 0.0, size=(0.06, 0.03, 0.03)),
          o("car_3", 0.45, -0.2, size=(0.14, 0.07, 0.05))), out=["car_2"])
sec("heldout", "plural", "child")
I("all of the blocks back into the toy box please", pick(O("block", n="all")), place(HELD, in_(O("toy box"))),
  scene=S(o("block_1", 0.4, 0.25, "red"), o("block_2", 0.4, 0.1, "blue"), o("block_3", 0.4, -0.05, "green"),
          o("toy-box_1", 0.65, -0.2, size=(0.3, 0.25, 0.15), receptacle=True)),
  out=[["block_1", "block_2", "block_3"], "toy-box_1"] * 3)
sec("heldout", "ordinal", "child")
I("the second dinosaur from the end", pick(O("dinosaur"), af=[("last", 2)]),
  scene=S(*row("dinosaur", 3)), out=["dinosaur_2"],
  note="three in a row: second from either end, in either frame, is the middle one")
sec("heldout", "unparsed", "child")
I("the one thats sparkly", pick(O("object"), un=["sparkly"]),
  scene=S(o("ball_1", 0.45, 0.15), o("block_1", 0.45, -0.15)), out=["defer"])
I("the yucky banana", pick(O("banana"), un=["yucky"]), scene=S(o("banana_1", 0.45, 0.0)), out=["defer"])
sec("heldout", "verb", "child")
I("pick up the doll and give her to me", pick(O("doll")),
  scene=S(o("doll_1", 0.45, 0.15, size=(0.06, 0.05, 0.2)), o("teddy-bear_1", 0.45, -0.15)), out=["doll_1"],
  note="'give her to me' = hand the doll over: the pick itself")
sec("heldout", "comparative", "child")
I("the bigger truck", pick(O("truck"), af=["largest"]),
  scene=S(o("truck_1", 0.45, 0.15, size=(0.2, 0.1, 0.1)), o("truck_2", 0.45, -0.15, size=(0.12, 0.06, 0.06))),
  out=["truck_1"])

# --------------------------------------------------------------- an instruction manual
sec("heldout", "relation", "manual")
I("Step 1: Remove the lid from the jar.", pick(O("lid"), on(O("jar"))),
  scene=S(o("jar_1", 0.5, 0.2), o("lid_1", 0.5, 0.2, z=0.13, size=(0.08, 0.08, 0.02)),
          o("lid_2", 0.4, -0.2, size=(0.08, 0.08, 0.02))), out=["lid_1"],
  note="a step label is formatting, consumed (README convention)")
sec("heldout", "unparsed", "manual")
I("Place the filter in the basket, mesh side up.", put(O("filter"), in_(O("basket")), dun=["mesh side up"]),
  scene=S(o("filter_1", 0.4, 0.15, size=(0.1, 0.1, 0.03)), o("basket_1", 0.65, -0.15)), out=["filter_1", "defer"],
  note="an orientation the program cannot carry, on the place")
I("Position the bowl on the tray so that it is centred.", put(O("bowl"), on(O("tray")), dun=["centred"]))
I("Deposit the folded towel in the basket.", put(O("towel"), in_(O("basket")), un=["folded"]),
  scene=S(o("towel_1", 0.4, 0.15, size=(0.2, 0.1, 0.04)), o("basket_1", 0.65, -0.15)), out=["defer"], src="formal")
sec("heldout", "plain", "manual")
I("Insert the battery into the slot.", put(O("battery"), in_(O("slot"))),
  scene=S(o("battery_1", 0.4, 0.15, size=(0.05, 0.015, 0.015)),
          o("slot_1", 0.6, -0.15, size=(0.07, 0.03, 0.03), graspable=False, receptacle=True)), out=["battery_1", "slot_1"])
sec("heldout", "plural", "manual")
I("Transfer the two screws to the tray.", pick(O("screw", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("screw_1", 0.4, 0.2, size=(0.02, 0.02, 0.04)), o("screw_2", 0.4, 0.05, size=(0.02, 0.02, 0.04)),
          o("tray_1", 0.65, -0.15)), out=[["screw_1", "screw_2"], "tray_1"] * 2)
sec("heldout", "negation", "manual")
I("Do not place the knife in the sink.", err=True,
  scene=S(o("knife_1", 0.4, 0.15), o("sink_1", 0.65, -0.15, **sink)), out=["defer"],
  note="a prohibition asks for no action")
sec("heldout", "multiword", "manual")
I("Return the measuring cup to the shelf.", put(O("measuring cup"), on(O("shelf"))),
  scene=S(o("measuring-cup_1", 0.4, 0.2), o("cup_1", 0.4, 0.0), o("shelf_1", 0.68, -0.2, **shelf)),
  out=["measuring-cup_1", "shelf_1"])
sec("heldout", "part", "manual")
stove_fr = [o("stove_1", 0.62, 0.0, graspable=False),
            o("burner_1", 0.52, 0.0, part="front burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
            o("burner_2", 0.72, 0.0, part="rear burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)]
I("Set the kettle on the rear burner.", put(O("kettle"), on(O("burner", part="rear burner"))),
  scene=S(o("kettle_1", 0.35, 0.3), *stove_fr), out=["kettle_1", "burner_2"])
sec("heldout", "verb-unsupported", "manual")
I("Ensure the lid is closed.", err=True)
I("Tighten the cap of the bottle.", err=True, scene=S(o("bottle_1", 0.5, 0.0)), out=["defer"])
sec("heldout", "comparative", "manual")
I("Place the smaller of the two cups inside the larger one.", pick(O("cup"), af=["smallest"]),
  place(HELD, in_(O("cup")), af=["largest"]),
  scene=S(o("cup_1", 0.45, 0.15, size=(0.11, 0.11, 0.12)), o("cup_2", 0.45, -0.15, size=(0.06, 0.06, 0.07))),
  out=["cup_2", "cup_1"], note="'the larger one' = the larger cup: the destination's superlative")
sec("heldout", "ordinal", "manual")
I("Locate the third jar from the left and remove it.", pick(O("jar"), af=[("leftmost", 3)]),
  scene=S(*row("jar", 4, dy=-0.15), cam=False), out=["jar_3"], note="'locate ... and remove it' = one pick")

# --------------------------------------------------------------- a nurse / caregiver
sec("heldout", "multiword", "caregiver")
I("could you pass me the pill bottle on the nightstand", pick(O("pill bottle"), on(O("nightstand"))),
  scene=S(o("nightstand_1", 0.55, 0.25, size=(0.3, 0.3, 0.3), graspable=False, receptacle=True),
          o("pill-bottle_1", 0.55, 0.25, z=0.34, size=(0.04, 0.04, 0.08)),
          o("pill-bottle_2", 0.4, -0.2, size=(0.04, 0.04, 0.08))), out=["pill-bottle_1"])
sec("heldout", "exclusion", "caregiver")
I("hand me the blue pill cup, not the white one", pick(O("pill cup", "blue", ex=[X("white")])),
  scene=S(o("pill-cup_1", 0.45, 0.15, "white", size=(0.04, 0.04, 0.04)),
          o("pill-cup_2", 0.45, -0.15, "blue", size=(0.04, 0.04, 0.04))), out=["pill-cup_2"])
sec("heldout", "plain", "caregiver")
I("please move the water jug to the bedside table", put(O("water jug"), on(O("bedside table"))))
sec("heldout", "relation", "caregiver")
I("set the tray down in front of the patient", put(O("tray"), front(O("patient"))))
I("can you get the spoon out of the bowl for me", pick(O("spoon"), in_(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.2), o("spoon_1", 0.5, 0.2, z=0.04), o("spoon_2", 0.4, -0.2)), out=["spoon_1"])
sec("heldout", "superlative", "caregiver")
I("take the left pill bottle, the one nearest you", pick(O("pill bottle"), af=["leftmost", "frontmost"], cue="robot"),
  scene=S(o("pill-bottle_1", 0.35, 0.25, size=(0.04, 0.04, 0.08)), o("pill-bottle_2", 0.6, 0.05, size=(0.04, 0.04, 0.08)),
          o("pill-bottle_3", 0.5, -0.25, size=(0.04, 0.04, 0.08))), out=["pill-bottle_1"],
  note="'nearest you' sets the robot frame for the whole phrase; bottle_1 is both leftmost and nearest")
sec("heldout", "politeness", "caregiver")
I("gently put the cup back on her tray", put(O("cup"), on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.15), o("tray_1", 0.62, -0.15)), out=["cup_1", "tray_1"],
  note="'back' and 'her' carry nothing the program needs")
sec("heldout", "unparsed", "caregiver")
I("the mug she left half full, take it away", pick(O("mug"), un=["left half full"]),
  scene=S(o("mug_1", 0.45, 0.15), o("mug_2", 0.45, -0.15)), out=["defer"],
  note="'left' is a verb here, not a direction")
I("bring the cup that has her name on it", pick(O("cup"), un=["name on it"]))

# --------------------------------------------------------------- indirect requests
sec("heldout", "attribute", "indirect")
I("I'd like the green apple", pick(O("apple", "green")),
  scene=S(o("apple_1", 0.45, 0.15, "red"), o("apple_2", 0.45, -0.15, "green")), out=["apple_2"],
  note="'I'd like the X' = a pick")
sec("heldout", "relation", "indirect")
I("I need the scissors from the drawer", pick(O("scissors"), in_(O("drawer"))),
  scene=S(o("drawer_1", 0.6, 0.2, size=(0.3, 0.3, 0.1), graspable=False, receptacle=True),
          o("scissors_1", 0.6, 0.2, z=0.03), o("scissors_2", 0.4, -0.2)), out=["scissors_1"])
sec("heldout", "politeness", "indirect")
I("it would be great if the bowl ended up on the shelf", put(O("bowl"), on(O("shelf"))),
  scene=S(o("bowl_1", 0.4, 0.15), o("shelf_1", 0.68, -0.15, **shelf)), out=["bowl_1", "shelf_1"],
  note="an indirect request: 'it would be great if X ended up on Y' = put X on Y")
I("i'd like you to put the lid on the pot", put(O("lid"), on(O("pot"))),
  scene=S(o("lid_1", 0.4, 0.15, size=(0.2, 0.2, 0.02)), o("pot_1", 0.62, -0.15)), out=["lid_1", "pot_1"])
sec("heldout", "superlative", "indirect")
I("what I want is the mug on the right", pick(O("mug"), af=["rightmost"]),
  scene=S(*row("mug", 2, y0=0.15, dy=-0.3), cam=False), out=["mug_2"])
sec("heldout", "plural", "indirect")
I("the apples should all end up in the basket", pick(O("apple", n="all")), place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("pear_1", 0.35, -0.15), o("basket_1", 0.65, -0.2)),
  out=[["apple_1", "apple_2"], "basket_1"] * 2)
I("I want both cups in the sink", pick(O("cup", n=2)), place(HELD, in_(O("sink"))),
  scene=S(o("cup_1", 0.4, 0.2), o("cup_2", 0.4, 0.0), o("sink_1", 0.65, -0.2, **sink)), out=[["cup_1", "cup_2"], "sink_1"] * 2)
sec("heldout", "ordinal", "indirect")
I("I'd like the second bowl from the right", pick(O("bowl"), af=[("rightmost", 2)]),
  scene=S(*row("bowl", 3)), out=["bowl_2"], note="three in a row: the second from either side is bowl_2")
sec("heldout", "negation", "indirect")
I("I don't want the red one, give me a different cup", pick(O("cup", ex=[X("red")])),
  scene=S(o("cup_1", 0.45, 0.15, "red"), o("cup_2", 0.45, -0.15, "white")), out=["cup_2"],
  note="'a different cup' contrasts with the excluded red one inside the same request: no 'other' flag")

# --------------------------------------------------------------- questions
sec("heldout", "relation", "question")
I("can you grab the mug by the kettle?", pick(O("mug"), near(O("kettle"))),
  scene=S(o("kettle_1", 0.5, 0.25), o("mug_1", 0.5, 0.12), o("mug_2", 0.45, -0.3)), out=["mug_1"])
I("would you mind taking the book off the shelf?", pick(O("book"), on(O("shelf"))),
  scene=S(o("shelf_1", 0.62, 0.2, **shelf), o("book_1", 0.62, 0.2, z=0.315), o("book_2", 0.4, -0.2)), out=["book_1"])
sec("heldout", "attribute", "question")
I("could you put the lemon in the small bowl?", put(O("lemon"), in_(O("bowl", s="small"))),
  scene=S(o("lemon_1", 0.4, 0.0), o("bowl_1", 0.62, 0.2, size=(0.11, 0.11, 0.05), size_attr="small"),
          o("bowl_2", 0.62, -0.2, size=(0.22, 0.22, 0.09), size_attr="large")), out=["lemon_1", "bowl_1"])
sec("heldout", "plural", "question")
I("will you put both forks next to the plate?", pick(O("fork", n=2)), place(HELD, nxt(O("plate"))),
  scene=S(o("fork_1", 0.4, 0.25), o("fork_2", 0.4, 0.1), o("spoon_1", 0.4, -0.05), o("plate_1", 0.65, -0.2)),
  out=[["fork_1", "fork_2"], "plate_1"] * 2)
sec("heldout", "relation", "question")
I("is it possible to move the jar behind the bowl?", put(O("jar"), behind(O("bowl"))),
  scene=S(o("jar_1", 0.35, 0.2), o("bowl_1", 0.5, -0.15), cam=False), out=["jar_1", "bowl_1"],
  note="'is it possible to' frames a request")
sec("heldout", "superlative", "question")
I("could you take the cup that's farthest from the sink?", pick(O("cup"), farthest(O("sink"))),
  scene=S(o("sink_1", 0.6, 0.3, **sink), o("cup_1", 0.4, 0.1), o("cup_2", 0.4, -0.3)), out=["cup_2"])
sec("heldout", "verb-unsupported", "question")
I("can you open the fridge?", err=True)
sec("heldout", "multiword", "question")
I("where's the salt shaker? grab it", pick(O("salt shaker")),
  scene=S(o("pepper-shaker_1", 0.45, 0.15), o("salt-shaker_1", 0.45, -0.15)), out=["salt-shaker_1"])
sec("heldout", "region", "question")
I("can you leave the teapot right in the middle of the table?", put(O("teapot"), on(T("center"))),
  note="'right in the middle': 'right' is an intensifier, not a side")
sec("heldout", "part", "question")
unit = [o("shelf_1", 0.65, 0.0, size=(0.25, 0.6, 0.5), graspable=False),
        o("shelf_2", 0.65, 0.0, cat="shelf", part="top shelf", part_of="shelf_1", z=0.45, size=(0.25, 0.6, 0.02),
          graspable=False, receptacle=True),
        o("shelf_3", 0.65, 0.0, cat="shelf", part="bottom shelf", part_of="shelf_1", z=0.1, size=(0.25, 0.6, 0.02),
          graspable=False, receptacle=True)]
I("could you take the mug from the top shelf?", pick(O("mug"), on(O("shelf", part="top shelf"))),
  scene=S(*unit, o("mug_1", 0.65, 0.1, z=0.51), o("mug_2", 0.65, -0.1, z=0.16)), out=["mug_1"])

# --------------------------------------------------------------- terse
sec("heldout", "relation", "terse")
I("spoon to left of bowl", put(O("spoon"), left(O("bowl"))),
  scene=S(o("spoon_1", 0.35, -0.25), o("bowl_1", 0.6, 0.0), cam=False), out=["spoon_1", "bowl_1"])
I("lid off pot", pick(O("lid"), on(O("pot"))),
  scene=S(o("pot_1", 0.5, 0.2), o("lid_1", 0.5, 0.2, z=0.13, size=(0.2, 0.2, 0.02)),
          o("lid_2", 0.4, -0.25, size=(0.2, 0.2, 0.02))), out=["lid_1"])
sec("heldout", "superlative", "terse")
I("smallest cup. tray.", put(O("cup"), on(O("tray")), af=["smallest"]),
  scene=S(o("cup_1", 0.4, 0.2, size=(0.09, 0.09, 0.11)), o("cup_2", 0.4, 0.0, size=(0.06, 0.06, 0.07)),
          o("tray_1", 0.65, -0.2)), out=["cup_2", "tray_1"])
sec("heldout", "negation", "terse")
I("cup not blue, to sink", put(O("cup", ex=[X("blue")]), in_(O("sink"))),
  scene=S(o("cup_1", 0.4, 0.2, "blue"), o("cup_2", 0.4, 0.0, "green"), o("sink_1", 0.65, -0.2, **sink)),
  out=["cup_2", "sink_1"], note="'to' a container = in")
sec("heldout", "plural", "terse")
I("all forks, drawer", pick(O("fork", n="all")), place(HELD, in_(O("drawer"))))
sec("heldout", "ordinal", "terse")
I("third mug from left", pick(O("mug"), af=[("leftmost", 3)]), scene=S(*row("mug", 3)), out=["defer"],
  note="robot: mug_3; camera: mug_1")
sec("heldout", "verb-unsupported", "terse")
I("drawer close", err=True)
sec("heldout", "other", "terse")
I("mug, other one", pick(O("mug", other=True)))
sec("heldout", "part", "terse")
I("spoon in top drawer", put(O("spoon"), in_(O("drawer", part="top drawer"))),
  scene=S(o("spoon_1", 0.4, 0.2), o("cabinet_1", 0.62, -0.25, graspable=False),
          o("drawer_1", 0.62, -0.25, part="top drawer", part_of="cabinet_1", z=0.33, graspable=False, receptacle=True),
          o("drawer_2", 0.62, -0.25, part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
            receptacle=True)), out=["spoon_1", "drawer_1"])

# --------------------------------------------------------------- non-native
sec("heldout", "attribute", "non-native")
I("please you give me the cup of red color", pick(O("cup", "red")),
  scene=S(o("cup_1", 0.45, 0.15, "white"), o("cup_2", 0.45, -0.15, "red")), out=["cup_2"])
sec("heldout", "superlative", "non-native")
I("take the bowl which is more near to the plate", pick(O("bowl"), closest(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.3), o("bowl_1", 0.5, 0.1), o("bowl_2", 0.5, -0.3)), out=["bowl_1"],
  note="'more near' of two = the nearest")
sec("heldout", "ellipsis", "non-native")
I("put the apple inside of basket and the banana also inside", put(O("apple"), in_(O("basket"))),
  pick(O("banana")), place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("banana_1", 0.35, -0.1), o("basket_1", 0.65, 0.0)),
  out=["apple_1", "basket_1", "banana_1", "basket_1"], note="'also inside' = in the same destination")
sec("heldout", "region", "non-native")
I("the cup is on the table left side, take it", pick(O("cup"), on(T("left"))),
  scene=S(o("cup_1", 0.5, 0.3), o("cup_2", 0.5, -0.3), cam=False), out=["cup_1"])
sec("heldout", "plural", "non-native")
I("make the two lemons to go in the bowl", pick(O("lemon", n=2)), place(HELD, in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lemon_2", 0.4, 0.05), o("lime_1", 0.4, -0.1), o("bowl_1", 0.65, -0.2)),
  out=[["lemon_1", "lemon_2"], "bowl_1"] * 2)
sec("heldout", "relation", "non-native")
I("i want that you put the fork near of the plate", put(O("fork"), near(O("plate"))),
  scene=S(o("fork_1", 0.35, 0.2), o("plate_1", 0.6, -0.15)), out=["fork_1", "plate_1"])
sec("heldout", "comparative", "non-native")
I("take the block, it is the one more big", pick(O("block"), af=["largest"]),
  scene=S(o("block_1", 0.45, 0.15, size=(0.04, 0.04, 0.04)), o("block_2", 0.45, -0.15, size=(0.08, 0.08, 0.08))),
  out=["block_2"])
sec("heldout", "cue-scope", "non-native")
I("put the cup to the right side of plate from me", put(O("cup"), right(O("plate")), cue="user"),
  scene=S(o("cup_1", 0.35, 0.2), o("plate_1", 0.6, -0.1), user=True), out=["cup_1", "plate_1"],
  note="one explicit frame: the goal is defined")

# --------------------------------------------------------------- formal
sec("heldout", "relation", "formal")
I("Kindly remove the spoon from the saucer and place it in the drawer.", pick(O("spoon"), on(O("saucer"))),
  place(HELD, in_(O("drawer"))),
  scene=S(o("saucer_1", 0.45, 0.2, size=(0.14, 0.14, 0.02), receptacle=True), o("spoon_1", 0.45, 0.2, z=0.03),
          o("spoon_2", 0.4, -0.1), o("drawer_1", 0.65, -0.25, size=(0.28, 0.28, 0.1), graspable=False, receptacle=True)),
  out=["spoon_1", "drawer_1"])
sec("heldout", "ordinal", "formal")
I("The second container from the right should be placed on the shelf.", pick(O("container"), af=[("rightmost", 2)]),
  place(HELD, on(O("shelf"))),
  scene=S(*row("container", 3, x=0.4), o("shelf_1", 0.72, 0.0, **shelf)), out=["container_2", "shelf_1"])
sec("heldout", "unparsed", "formal")
I("Please refrain from touching the glass; instead, retrieve the mug.",
  pick(O("mug"), un=["refrain from touching the glass"]),
  scene=S(o("glass_1", 0.45, 0.1), o("mug_1", 0.45, -0.1)), out=["defer"],
  note="a constraint on how to act that the program cannot carry: reported on the pick")
sec("heldout", "politeness", "formal")
I("Would you be so good as to hand me the butter knife.", pick(O("butter knife")),
  scene=S(o("butter-knife_1", 0.45, 0.12, size=(0.18, 0.02, 0.01)), o("fork_1", 0.45, -0.12)), out=["butter-knife_1"])
sec("heldout", "cue-scope", "formal")
I("It is requested that the cup be placed to the left of the kettle, as viewed by the user.",
  put(O("cup"), left(O("kettle")), cue="user"),
  scene=S(o("cup_1", 0.35, 0.25), o("kettle_1", 0.6, 0.0), user=True), out=["cup_1", "kettle_1"])
sec("heldout", "superlative", "formal")
I("Select the lemon that is situated furthest from the basket.", pick(O("lemon"), farthest(O("basket"))),
  scene=S(o("basket_1", 0.5, 0.3), o("lemon_1", 0.5, 0.08), o("lemon_2", 0.45, -0.25)), out=["lemon_2"])
sec("heldout", "plural", "formal")
I("Place each of the three cups upon the tray.", pick(O("cup", n=3)), place(HELD, on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.25), o("cup_2", 0.4, 0.1), o("cup_3", 0.4, -0.05), o("tray_1", 0.68, -0.15)),
  out=[["cup_1", "cup_2", "cup_3"], "tray_1"] * 3)
sec("heldout", "region", "formal")
I("Relocate the vase from the windowsill to the table centre.", pick(O("vase"), on(O("windowsill"))),
  place(HELD, on(T("center"))))
