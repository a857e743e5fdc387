"""Test split, part C (held out): more scene-labelled crowd descriptions in voices kept out of
dev (typed chat, spoken self-corrections), and hard negatives."""
# flake8: noqa
from build import I, sec
from kit import *

sec("test", "relation", "spoken")
I("the can, um, the one behind the box from your side", pick(O("can"), behind(O("box")), cue="robot"),
  scene=S(o("box_1", 0.5, 0.0), o("can_1", 0.66, 0.0), o("can_2", 0.34, 0.0)), out=["can_1"])
I("grab the spoon by the cup", pick(O("spoon"), near(O("cup"))),
  scene=S(o("cup_1", 0.5, 0.25), o("spoon_1", 0.5, 0.37), o("spoon_2", 0.5, -0.3)), out=["spoon_1"])
I("the block on the book, yeah, take that", pick(O("block"), on(O("book"))),
  scene=S(o("book_1", 0.45, -0.15), o("block_1", 0.45, -0.15, z=0.055), o("block_2", 0.45, 0.2)), out=["block_1"])
I("that orange next to the knife, grab it", pick(O("orange"), nxt(O("knife"))),
  scene=S(o("knife_1", 0.5, 0.0), o("orange_1", 0.5, 0.07, "orange"), o("orange_2", 0.5, -0.35, "orange")),
  out=["orange_1"])

sec("test", "attribute", "typed")
I("grab the blu cup", pick(O("cup", "blue")),
  scene=S(o("cup_1", 0.45, 0.12, "blue"), o("cup_2", 0.45, -0.12, "red")), out=["cup_1"])
I("pick up the black bowl", pick(O("bowl", "black")),
  scene=S(o("bowl_1", 0.45, 0.12, "white"), o("bowl_2", 0.45, -0.12, "white")), out=["defer"], note="no black bowl")
I("take the red block", pick(O("block", "red")),
  scene=S(*[o(f"block_{i + 1}", 0.35 + 0.1 * (i // 4), 0.3 - 0.2 * (i % 4),
              ["blue", "green", "yellow", "blue", "green", "red", "blue", "yellow", "green", "blue", "yellow",
               "green"][i]) for i in range(12)]), out=["block_6"], note="one red block among 12")
I("grab the glass cup not the plastic one", pick(O("cup", m="glass", ex=[X(m="plastic")])),
  scene=S(o("cup_1", 0.45, 0.12, material="plastic"), o("cup_2", 0.45, -0.12, material="glass")), out=["cup_2"])
I("pick the small plate", pick(O("plate", s="small")),
  scene=S(o("plate_1", 0.45, 0.15, size=(0.25, 0.25, 0.02), size_attr="large"),
          o("plate_2", 0.45, -0.15, size=(0.15, 0.15, 0.02), size_attr="small")), out=["plate_2"])

sec("test", "ordinal", "benchmark-paraphrase")
I("pick up the second plate from the right and put it on the tray", pick(O("plate"), af=[("rightmost", 2)]),
  place(HELD, on(O("tray"))),
  scene=S(*row("plate", 3, x=0.45, y0=0.3, dy=-0.25), o("tray_1", 0.75, 0.0), cam=False), out=["plate_2", "tray_1"])
I("put the third bowl from the left in the sink", put(O("bowl"), in_(O("sink")), af=[("leftmost", 3)]))
I("put the first mug on the left onto the plate", put(O("mug"), on(O("plate")), af=["leftmost"]),
  scene=S(*row("mug", 3, x=0.4), o("plate_1", 0.7, 0.0), cam=False), out=["mug_1", "plate_1"])

sec("test", "negation", "spoken")
I("not that one, the blue cup", pick(O("cup", "blue", other=True)),
  note="'not that one' = an earlier referent: other")
I("wait, not the red block, the green one", pick(O("block", "green", ex=[O("block", "red")])),
  scene=S(o("block_1", 0.45, 0.12, "red"), o("block_2", 0.45, -0.12, "green")), out=["block_2"])
I("the cup that isn't on the plate, get it", pick(O("cup"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, -0.2), o("cup_1", 0.5, -0.2, z=0.07), o("cup_2", 0.4, 0.2), o("cup_3", 0.6, 0.25)),
  out=["defer"], note="two cups are not on the plate")

sec("test", "superlative", "benchmark-paraphrase")
I("pick up the bowl farthest from the plate and put it on the stove", pick(O("bowl"), farthest(O("plate"))),
  place(HELD, on(O("stove"))),
  scene=S(o("plate_1", 0.45, 0.3), o("bowl_1", 0.45, 0.1), o("bowl_2", 0.45, -0.3), o("stove_1", 0.75, 0.0)),
  out=["bowl_2", "stove_1"])
I("put the mug closest to the robot on the plate", put(O("mug"), on(O("plate")), af=["frontmost"], cue="robot"),
  scene=S(*col("mug", 3, y=0.2), o("plate_1", 0.6, -0.2)), out=["mug_1", "plate_1"])
I("put the biggest apple in the basket", put(O("apple"), in_(O("basket")), af=["largest"]),
  scene=S(o("apple_1", 0.4, 0.25, size=(0.07, 0.07, 0.07)), o("apple_2", 0.4, 0.05, size=(0.1, 0.1, 0.1)),
          o("basket_1", 0.65, -0.2)), out=["apple_2", "basket_1"])

sec("test", "middle", "typed")
I("grab the middle cup pls", pick(O("cup"), af=["middle"]), scene=S(*row("cup", 5, dy=-0.12)), out=["cup_3"])
I("pick the middle 1 of the bowls", pick(O("bowl"), af=["middle"]), scene=S(*col("bowl", 3, dx=0.15)), out=["bowl_2"])
I("take the green block in the middle", pick(O("block", "green"), af=["middle"]),
  scene=S(*row("block", 4, colors=["green", "green", "red", "green"])), out=["block_2"],
  note="green blocks at y .3 .1 -.3: the middle is block_2")

sec("test", "ellipsis", "typed")
I("put the cup on the plate and the spoon next to it", put(O("cup"), on(O("plate"))), pick(O("spoon")),
  place(HELD, nxt(DEST)),
  scene=S(o("cup_1", 0.35, 0.2), o("spoon_1", 0.35, -0.2), o("plate_1", 0.6, 0.0)),
  out=["cup_1", "plate_1", "spoon_1", ["plate_1", "cup_1"]],
  note="'it' = the plate or the cup now on it")
I("put the mug in the basket and the milk too", put(O("mug"), in_(O("basket"))), pick(O("milk")),
  place(HELD, in_(DEST)),
  scene=S(o("mug_1", 0.35, 0.2), o("milk_1", 0.35, -0.2), o("basket_1", 0.65, 0.0)),
  out=["mug_1", "basket_1", "milk_1", "basket_1"])

sec("test", "plural", "typed")
I("put both apples in the bowl", pick(O("apple", n=2)), place(HELD, in_(O("bowl"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("bowl_1", 0.65, 0.0)), out=[["apple_1", "apple_2"], "bowl_1"] * 2)
I("put the 2 cups on the tray", pick(O("cup", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.2), o("cup_2", 0.4, 0.0), o("cup_3", 0.4, -0.2), o("tray_1", 0.65, 0.0)), out=["defer"],
  note="three cups for 'the 2 cups'")

sec("test", "pronoun", "spoken")
I("okay and that one you're holding, put it in the bowl", place(HELD, in_(O("bowl"))),
  scene=S(o("lemon_1", 0.3, 0.0, z=0.3), o("bowl_1", 0.6, 0.1), held="lemon_1"), out=["bowl_1"])
I("put it on the tray", place(HELD, on(O("tray"))), scene=S(o("tray_1", 0.6, 0.1), o("cup_1", 0.4, 0.2)),
  out=["defer"], note="nothing is held")

sec("test", "region", "typed")
I("grab the cup in the front of the table from ur view", pick(O("cup"), on(T("front")), cue="robot"),
  scene=S(o("cup_1", 0.3, 0.0), o("cup_2", 0.7, 0.05)), out=["cup_1"])
I("pick the apple from the center of the table", pick(O("apple"), on(T("center"))),
  scene=S(o("apple_1", 0.5, 0.0), o("apple_2", 0.3, 0.3), o("apple_3", 0.7, -0.3), o("apple_4", 0.3, -0.3)),
  out=["apple_1"])

sec("test", "comparative", "typed")
I("grab the bowl bigger than the plate", pick(O("bowl"), A("larger_than", O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.2, size=(0.1, 0.1, 0.05)), o("bowl_2", 0.4, -0.1, size=(0.22, 0.22, 0.09)),
          o("plate_1", 0.65, 0.0, size=(0.18, 0.18, 0.02))), out=["bowl_2"])
I("take the smaller of the two boxes", pick(O("box"), af=["smallest"]),
  scene=S(o("box_1", 0.45, 0.15, size=(0.1, 0.08, 0.1)), o("box_2", 0.45, -0.15, size=(0.2, 0.15, 0.2))),
  out=["box_1"])

sec("test", "cue-scope", "typed")
I("from ur view pick the left mug and put it next to the bowl", pick(O("mug"), af=["leftmost"], cue="robot"),
  place(HELD, nxt(O("bowl")), cue="robot"),
  scene=S(*row("mug", 2, x=0.35), o("bowl_1", 0.65, 0.0)), out=["mug_1", "bowl_1"])
I("camera view: grab the cup on the right", pick(O("cup"), af=["rightmost"], cue="camera"),
  scene=S(*row("cup", 3)), out=["cup_1"], note="camera right = +y")
