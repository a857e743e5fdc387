"""Dev split, part D: crowd-style descriptions of duplicates (relations, attributes), more of
every class in the crowd / benchmark voices."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- relations between duplicates
sec("dev", "relation", "crowd")
I("pick the cup to the left of the bowl", pick(O("cup"), left(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0), o("cup_1", 0.5, 0.15), o("cup_2", 0.5, -0.15)), out=["defer"],
  note="frames disagree")
I("pick the cup to the left of the bowl", pick(O("cup"), left(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0), o("cup_1", 0.5, 0.15), o("cup_2", 0.5, -0.15), cam=False), out=["cup_1"])
I("grab the apple behind the plate", pick(O("apple"), behind(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("apple_1", 0.68, 0.0), o("apple_2", 0.32, 0.0), cam=False), out=["apple_1"])
I("take the block between the two cups", pick(O("block"), *between(O("cup"), O("cup"))),
  scene=S(o("cup_1", 0.5, 0.2), o("cup_2", 0.5, -0.2), o("block_1", 0.5, 0.0), o("block_2", 0.3, 0.35)),
  out=["block_1"])
I("the mug in front of the toaster, grab that", pick(O("mug"), front(O("toaster"))))
I("pick the lemon on the plate", pick(O("lemon"), on(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.15), o("lemon_1", 0.5, 0.15, z=0.05), o("lemon_2", 0.45, -0.2)), out=["lemon_1"])
I("get the spoon in the mug", pick(O("spoon"), in_(O("mug"))))
I("pick up the bowl under the sponge", pick(O("bowl"), under(O("sponge"))))
I("grab the can near the red plate", pick(O("can"), near(O("plate", "red"))),
  scene=S(o("plate_1", 0.45, 0.25, "red"), o("plate_2", 0.45, -0.25, "blue"), o("can_1", 0.45, 0.08),
          o("can_2", 0.45, -0.4)), out=["can_1"])
I("take the banana next to the bowl near the cup", pick(O("banana"), nxt(O("bowl")), near(O("cup"), 0)),
  scene=S(o("bowl_1", 0.4, 0.25), o("cup_1", 0.4, 0.4), o("banana_1", 0.57, 0.25), o("bowl_2", 0.4, -0.25),
          o("banana_2", 0.57, -0.25)), out=["banana_1"])
I("pick the pear that is right of the can from my point of view", pick(O("pear"), right(O("can")), cue="user"),
  scene=S(o("can_1", 0.5, 0.0), o("pear_1", 0.5, 0.15), o("pear_2", 0.5, -0.15)), out=["pear_1"],
  note="user = camera: its right is +y")
I("grab the tomato left of the bowl from the robot's side", pick(O("tomato"), left(O("bowl")), cue="robot"),
  scene=S(o("bowl_1", 0.5, 0.0), o("tomato_1", 0.5, 0.15), o("tomato_2", 0.5, -0.15)), out=["tomato_1"])
I("put the cup behind the plate", put(O("cup"), behind(O("plate"))),
  scene=S(o("cup_1", 0.35, 0.2), o("plate_1", 0.5, -0.1)), out=["defer"],
  note="place behind with robot vs camera views: opposite goals")
I("put the cup behind the plate from your view", put(O("cup"), behind(O("plate")), cue="robot"),
  scene=S(o("cup_1", 0.35, 0.2), o("plate_1", 0.5, -0.1)), out=["cup_1", "plate_1"])
I("pick the apple closest to the red bowl", pick(O("apple"), closest(O("bowl", "red"))),
  scene=S(o("bowl_1", 0.5, 0.3, "red"), o("bowl_2", 0.5, -0.3, "green"), o("apple_1", 0.5, 0.12),
          o("apple_2", 0.5, -0.15)), out=["apple_1"])
I("take the fork farthest from the plate", pick(O("fork"), farthest(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("fork_1", 0.5, 0.18), o("fork_2", 0.5, -0.4)), out=["fork_2"])
I("the cup beside the kettle please", pick(O("cup"), nxt(O("kettle"))))

sec("dev", "relation", "spoken")
I("uh grab the cup. the one by the bowl", pick(O("cup"), near(O("bowl"))),
  note="'by' = near")
I("the apple on the plate, yeah that one, pick it up", pick(O("apple"), on(O("plate"))),
  scene=S(o("plate_1", 0.5, -0.1), o("apple_1", 0.5, -0.1, z=0.06), o("apple_2", 0.4, 0.25)), out=["apple_1"])
I("so the can that's next to the bottle, get that", pick(O("can"), nxt(O("bottle"))))

# --------------------------------------------------------------- attributes
sec("dev", "attribute", "crowd")
blocks15 = [o(f"block_{i + 1}", 0.35 + 0.1 * (i // 5), 0.3 - 0.15 * (i % 5),
              ["red", "blue", "green", "blue", "red", "green", "blue", "yellow", "red", "blue", "green", "red",
               "blue", "green", "red"][i]) for i in range(15)]
I("pick up the yellow block", pick(O("block", "yellow")), scene=S(*blocks15), out=["block_8"],
  note="one yellow block among 15")
I("pick up the yellow block", pick(O("block", "yellow")),
  scene=S(*blocks15[:14], o("block_15", 0.55, -0.3, "yellow")), out=["defer"], note="two yellow blocks")
I("grab the black bowl", pick(O("bowl", "black")),
  scene=S(o("bowl_1", 0.45, 0.1, "blue"), o("plate_1", 0.55, -0.15)), out=["defer"],
  note="the only bowl is blue: missing-target")
I("take the big bowl", pick(O("bowl", s="large")),
  scene=S(o("bowl_1", 0.45, 0.15, size=(0.2, 0.2, 0.08), size_attr="large"),
          o("bowl_2", 0.45, -0.15, size=(0.1, 0.1, 0.05), size_attr="small")), out=["bowl_1"])
I("pick the wooden spoon", pick(O("spoon", m="wood")),
  scene=S(o("spoon_1", 0.45, 0.1, material="wood"), o("spoon_2", 0.45, -0.1, material="metal")), out=["spoon_1"])
I("grab the metal cup", pick(O("cup", m="metal")),
  scene=S(o("cup_1", 0.45, 0.1, material="glass"), o("cup_2", 0.45, -0.1, material="metal")), out=["cup_2"])
I("get the small red apple", pick(O("apple", "red", "small")))
I("pick the green one", pick(O("object", "green")),
  scene=S(o("apple_1", 0.45, 0.1, "red"), o("lime_1", 0.45, -0.1, "green")), out=["lime_1"])
I("take the purple eggplant", pick(O("eggplant", "purple")),
  scene=S(o("eggplant_1", 0.5, 0.14, "purple"), o("eggplant_2", 0.5, -0.14, "white")), out=["eggplant_1"])
I("pick the orange bowl", pick(O("bowl", "orange")),
  scene=S(o("bowl_1", 0.45, 0.15, "orange"), o("bowl_2", 0.45, -0.15, "red")), out=["bowl_1"])
I("grab the glass jar", pick(O("jar", m="glass")))
I("put the red block on the blue plate", put(O("block", "red"), on(O("plate", "blue"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "blue"), o("plate_1", 0.6, 0.2, "red"),
          o("plate_2", 0.6, -0.2, "blue")), out=["block_1", "plate_2"])
I("put the blue block on the red plate", put(O("block", "blue"), on(O("plate", "red"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "blue"), o("plate_1", 0.6, 0.2, "red"),
          o("plate_2", 0.6, -0.2, "blue")), out=["block_2", "plate_1"])
I("the blue block closest to the orange block, pick it", pick(O("block", "blue"), closest(O("block", "orange"))),
  scene=S(o("block_1", 0.4, 0.25, "blue"), o("block_2", 0.4, -0.25, "blue"), o("block_3", 0.4, 0.37, "yellow"),
          o("block_4", 0.55, -0.3, "orange")), out=["block_2"])

# --------------------------------------------------------------- more ordinals / superlatives (benchmark voice)
sec("dev", "ordinal", "benchmark-paraphrase")
I("pick up the second black bowl from the left and place it on the plate",
  pick(O("bowl", "black"), af=[("leftmost", 2)]), place(HELD, on(O("plate"))),
  scene=S(*row("bowl", 3, colors=["black"] * 3, dy=-0.18), o("plate_1", 0.7, 0.0), cam=False),
  out=["bowl_2", "plate_1"])
I("stack the black bowl at the front on the black bowl in the middle",
  pick(O("bowl", "black"), af=["frontmost"]), place(HELD, on(O("bowl", "black")), af=["middle"]),
  note="the destination's 'middle' is the place's anchor-free constraint")
I("put the last cup in the row on the tray", put(O("cup"), on(O("tray")), af=["last"], un=["row"]))
I("place the first apple on the left into the bowl", put(O("apple"), in_(O("bowl")), af=["leftmost"]),
  note="'first ... on the left' = leftmost, rank 1")

sec("dev", "superlative", "benchmark-paraphrase")
I("pick up the bowl closest to the stove and put it on the plate",
  pick(O("bowl"), closest(O("stove"))), place(HELD, on(O("plate"))),
  scene=S(o("stove_1", 0.6, 0.3), o("bowl_1", 0.45, 0.3), o("bowl_2", 0.45, -0.2), o("plate_1", 0.7, -0.2)),
  out=["bowl_1", "plate_1"])
I("put the leftmost mug on the right plate", pick(O("mug"), af=["leftmost"]),
  place(HELD, on(O("plate")), af=["rightmost"]),
  scene=S(*row("mug", 2, x=0.4), *row("plate", 2, x=0.65, y0=0.25, dy=-0.5), cam=False), out=["mug_1", "plate_2"])
I("move the frontmost can to the back of the table", pick(O("can"), af=["frontmost"]), place(HELD, on(T("back"))))
I("take the smallest block and put it on the biggest one", pick(O("block"), af=["smallest"]),
  place(HELD, on(O("block")), af=["largest"]),
  scene=S(o("block_1", 0.4, 0.2, size=(0.04, 0.04, 0.04)), o("block_2", 0.5, 0.0, size=(0.06, 0.06, 0.06)),
          o("block_3", 0.45, -0.2, size=(0.08, 0.08, 0.08))), out=["block_1", "block_3"],
  note="'the biggest one' = the biggest block: the destination's superlative")

# --------------------------------------------------------------- negation / other in the benchmark voice
sec("dev", "negation", "benchmark-paraphrase")
I("put the bowl that is not on the plate onto the stove", put(O("bowl"), on(O("stove")), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.45, 0.2), o("bowl_1", 0.45, 0.2, z=0.05), o("bowl_2", 0.4, -0.1), o("stove_1", 0.65, -0.2)),
  out=["bowl_2", "stove_1"])
I("pick up the mug that isn't in the basket and put it on the plate",
  pick(O("mug"), in_(O("basket"), neg=True)), place(HELD, on(O("plate"))))
I("put every bowl except the black one on the tray", pick(O("bowl", n="all", ex=[X("black")])),
  place(HELD, on(O("tray"))))

# --------------------------------------------------------------- regions / parts (crowd voice)
sec("dev", "region", "crowd")
I("put the mug in the front right corner of the table", put(O("mug"), on(T("front_right"))))
I("move the apple to the middle of the table", put(O("apple"), on(T("center"))))
I("grab the cup at the back of the table", pick(O("cup"), on(T("back"))),
  scene=S(o("cup_1", 0.7, 0.0), o("cup_2", 0.3, 0.1), cam=False), out=["cup_1"])
I("put the banana on the right side of the table from my view", put(O("banana"), on(T("right")), cue="user"))
I("take the block in the left corner", pick(O("block"), on(T("left")), un=["corner"]),
  note="'corner' without front/back")

sec("dev", "part", "crowd")
stove = [o("stove_1", 0.6, 0.0, graspable=False),
         o("burner_1", 0.5, 0.0, part="front burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
         o("burner_2", 0.7, 0.0, part="back burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)]
I("set the pot on the front burner", put(O("pot"), on(O("burner", part="front burner"))),
  scene=S(o("pot_1", 0.35, 0.3), *stove), out=["pot_1", "burner_1"])
I("set the pot on the back burner of the stove", put(O("pot"), on(O("burner", part="back burner", of=O("stove")))),
  scene=S(o("pot_1", 0.35, 0.3), *stove), out=["pot_1", "burner_2"])
I("put the kettle on the left burner", put(O("kettle"), on(O("burner", part="left burner"))),
  scene=S(o("kettle_1", 0.35, 0.3), *stove), out=["kettle_1", "defer"], note="no left burner in the scene")
I("take the cup out of the top drawer", pick(O("cup"), in_(O("drawer", part="top drawer"))))

# --------------------------------------------------------------- verbs (benchmark voice)
sec("dev", "verb", "benchmark-paraphrase")
I("lift the ketchup bottle and drop it into the basket", pick(O("ketchup bottle")), place(HELD, in_(O("basket"))))
I("bring the milk over to the plate", put(O("milk"), on(O("plate"))), note="'over' is a particle")
I("grab the butter and set it next to the cream cheese", pick(O("butter")), place(HELD, nxt(O("cream cheese"))))
I("move the moka pot onto the stove", put(O("moka pot"), on(O("stove"))))
I("stack the small bowl on the big bowl", put(O("bowl", s="small"), on(O("bowl", s="large"))),
  scene=S(o("bowl_1", 0.45, 0.15, size=(0.18, 0.18, 0.08), size_attr="large"),
          o("bowl_2", 0.45, -0.15, size=(0.1, 0.1, 0.05), size_attr="small")), out=["bowl_2", "bowl_1"])
