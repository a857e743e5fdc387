"""Dev split, part H: more crowd descriptions of duplicates and benchmark paraphrases."""
# flake8: noqa
from build import I, sec
from kit import *

sec("dev", "ordinal", "crowd")
I("pick the third plate from the right", pick(O("plate"), af=[("rightmost", 3)]),
  scene=S(*row("plate", 4, dy=-0.2), cam=False), out=["plate_2"])
I("grab the second yellow block from my right", pick(O("block", "yellow"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("block", 4, dy=-0.15, colors=["yellow", "yellow", "blue", "yellow"]), user=True), out=["block_2"],
  note="user right = +y: yellows block_1, block_2, block_4")
I("take the last cup on the left", pick(O("cup"), af=["leftmost"]), note="'last ... on the left' = leftmost")
I("get the second can from the left as I look at it", pick(O("can"), af=[("leftmost", 2)], cue="user"))

sec("dev", "superlative", "crowd")
I("take the green cup closest to the plate", pick(O("cup", "green"), closest(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("cup_1", 0.5, 0.16, "blue"), o("cup_2", 0.5, -0.2, "green"),
          o("cup_3", 0.5, 0.35, "green")), out=["cup_2"])
I("the bottle farthest from the sink", pick(O("bottle"), farthest(O("sink"))))
I("pick the smallest of the red blocks", pick(O("block", "red"), af=["smallest"]),
  scene=S(o("block_1", 0.4, 0.2, "red", size=(0.06, 0.06, 0.06)), o("block_2", 0.4, 0.0, "red", size=(0.04, 0.04, 0.04)),
          o("block_3", 0.4, -0.2, "blue", size=(0.03, 0.03, 0.03))), out=["block_2"])

sec("dev", "negation", "crowd")
I("pick the plate that doesn't have anything on it", pick(O("plate"), un=["doesn't have anything on it"]),
  note="'nothing on it' has no slot (no 'empty' constraint)")
I("grab the banana that is not in the bowl", pick(O("banana"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2), o("banana_1", 0.5, 0.2, z=0.04), o("banana_2", 0.4, -0.2)), out=["banana_2"])
I("take a mug, just not the white one", pick(O("mug", ex=[X("white")])),
  scene=S(o("mug_1", 0.45, 0.12, "white"), o("mug_2", 0.45, -0.12, "red")), out=["mug_2"])

sec("dev", "relation", "crowd")
I("pick the cup in front of the red bowl", pick(O("cup"), front(O("bowl", "red"))),
  scene=S(o("bowl_1", 0.55, 0.2, "red"), o("bowl_2", 0.55, -0.2, "blue"), o("cup_1", 0.4, 0.2), o("cup_2", 0.4, -0.2),
          cam=False), out=["cup_1"])
I("grab the block to the right of the green block", pick(O("block"), right(O("block", "green"))),
  scene=S(o("block_1", 0.5, 0.0, "green"), o("block_2", 0.5, -0.12, "red"), o("block_3", 0.5, 0.12, "red"), cam=False),
  out=["block_2"])
I("pick the lemon that is near the blue plate", pick(O("lemon"), near(O("plate", "blue"))))
I("take the apple behind the bowl from your side", pick(O("apple"), behind(O("bowl")), cue="robot"),
  scene=S(o("bowl_1", 0.5, 0.0), o("apple_1", 0.66, 0.0), o("apple_2", 0.34, 0.0)), out=["apple_1"])

sec("dev", "coordination", "crowd")
I("put the cup on the tray and the bowl on the plate", put(O("cup"), on(O("tray"))), put(O("bowl"), on(O("plate"))),
  scene=S(o("cup_1", 0.35, 0.2), o("bowl_1", 0.35, -0.2), o("tray_1", 0.65, 0.2), o("plate_1", 0.65, -0.2)),
  out=["cup_1", "tray_1", "bowl_1", "plate_1"])
I("move the orange and the pear into the basket", put(O("orange"), in_(O("basket"))), put(O("pear"), in_(O("basket"))),
  scene=S(o("orange_1", 0.35, 0.2, "orange"), o("pear_1", 0.35, -0.05), o("basket_1", 0.65, -0.1)),
  out=["orange_1", "basket_1", "pear_1", "basket_1"])

sec("dev", "plural", "benchmark-paraphrase")
I("put both black bowls in the top drawer", pick(O("bowl", "black", n=2)),
  place(HELD, in_(O("drawer", part="top drawer"))))
I("place all the mugs on the tray", pick(O("mug", n="all")), place(HELD, on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.2), o("mug_2", 0.4, -0.05), o("tray_1", 0.65, 0.0)),
  out=[["mug_1", "mug_2"], "tray_1"] * 2)

sec("dev", "ellipsis", "benchmark-paraphrase")
I("put the bowl on the stove and the moka pot to its left", put(O("bowl"), on(O("stove"))), pick(O("moka pot")),
  place(HELD, left(DEST)))
I("put the soup in the basket and the sauce in it too", put(O("soup"), in_(O("basket"))), pick(O("sauce")),
  place(HELD, in_(DEST)), note="'in it too' = in the previous destination")

sec("dev", "region", "benchmark-paraphrase")
I("pick up the bowl on the right side of the table and put it on the plate", pick(O("bowl"), on(T("right"))),
  place(HELD, on(O("plate"))))
I("put the ramekin at the back of the table", put(O("ramekin"), on(T("back"))))
I("take the cup from the front right of the table", pick(O("cup"), on(T("front_right"))),
  scene=S(o("cup_1", 0.32, -0.3), o("cup_2", 0.68, 0.3), o("cup_3", 0.68, -0.3), o("cup_4", 0.32, 0.3), cam=False),
  out=["cup_1"])

sec("dev", "part", "benchmark-paraphrase")
I("open the top drawer and take out the bowl", err=True, cls="verb-unsupported")
I("put the cup in the right compartment of the caddy",
  put(O("cup"), in_(O("compartment", part="right compartment", of=O("caddy")))))
I("place the pot on the stove's left burner", put(O("pot"), on(O("burner", part="left burner", of=O("stove")))),
  scene=S(o("pot_1", 0.35, 0.3), o("stove_1", 0.6, -0.1, graspable=False),
          o("burner_1", 0.6, 0.0, part="left burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
          o("burner_2", 0.6, -0.2, part="right burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)),
  out=["pot_1", "burner_1"])

sec("dev", "verb", "crowd")
I("pick the sponge up", pick(O("sponge")), scene=S(o("sponge_1", 0.45, 0.1), o("cup_1", 0.45, -0.1)),
  out=["sponge_1"])
I("lay the spoon next to the bowl", put(O("spoon"), nxt(O("bowl"))))
I("place the lime onto the plate", put(O("lime"), on(O("plate"))),
  scene=S(o("lime_1", 0.4, 0.15), o("lemon_1", 0.4, -0.05), o("plate_1", 0.65, -0.15)), out=["lime_1", "plate_1"])

sec("dev", "multiword", "crowd")
I("grab the soda can", pick(O("soda can")), scene=S(o("soda-can_1", 0.45, 0.1), o("soup-can_1", 0.45, -0.1)),
  out=["soda-can_1"])
I("take the can", pick(O("can")), scene=S(o("soda-can_1", 0.45, 0.1), o("soup-can_1", 0.45, -0.1)),
  out=["defer"], note="head match on two different cans")
I("put the tennis ball in the basket", put(O("tennis ball"), in_(O("basket"))))

sec("dev", "attribute", "crowd")
I("pick the grey mug", pick(O("mug", "gray")), note="British spelling: the canonical colour",
  scene=S(o("mug_1", 0.45, 0.1, "gray"), o("mug_2", 0.45, -0.1, "white")), out=["mug_1"])
I("grab the plastic bottle", pick(O("bottle", m="plastic")),
  scene=S(o("bottle_1", 0.45, 0.1, material="glass"), o("bottle_2", 0.45, -0.1, material="plastic")), out=["bottle_2"])
I("take the large red apple", pick(O("apple", "red", "large")))

sec("dev", "comparative", "crowd")
I("pick the cup that is bigger than the mug", pick(O("cup"), A("larger_than", O("mug"))),
  scene=S(o("cup_1", 0.4, 0.2, size=(0.12, 0.12, 0.14)), o("cup_2", 0.4, -0.1, size=(0.06, 0.06, 0.07)),
          o("mug_1", 0.6, 0.0)), out=["cup_1"])
I("grab the shorter candle", pick(O("candle"), af=["shortest"]))

sec("dev", "cue-scope", "crowd")
I("from the robot's point of view, put the leftmost apple in the bowl",
  put(O("apple"), in_(O("bowl")), af=["leftmost"], cue="robot"),
  scene=S(*row("apple", 3, x=0.35), o("bowl_1", 0.7, 0.0)), out=["apple_1", "bowl_1"])

sec("dev", "frame-conflict", "crowd")
I("pick the mug on the right from my side and from yours", pick(O("mug"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(*row("mug", 2)), out=["defer"])

sec("dev", "unparsed", "crowd")
I("pick the cup that's still warm", pick(O("cup"), un=["still warm"]))
I("grab the mug that smells of coffee", pick(O("mug"), un=["smells of coffee"]))

sec("dev", "pronoun", "crowd")
I("place what you grabbed on the tray", place(HELD, on(O("tray"))),
  scene=S(o("cup_1", 0.3, 0.0, z=0.3), o("tray_1", 0.6, 0.1), held="cup_1"), out=["tray_1"])

sec("dev", "middle", "crowd")

sec("dev", "other", "crowd")
I("put one lemon on the plate and the other lemon in the bowl", put(O("lemon"), on(O("plate"))),
  put(O("lemon", other=True), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.35, 0.2), o("lemon_2", 0.35, -0.2), o("plate_1", 0.65, 0.2), o("bowl_1", 0.65, -0.2)),
  out=["defer"], note="'one lemon' = either: the program cannot say so; grounding asks")
