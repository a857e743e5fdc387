"""Dev split, part F: more crowd descriptions of duplicates with scenes, more benchmark
paraphrases, spoken fragments."""
# flake8: noqa
from build import I, sec
from kit import *

sec("dev", "ordinal", "crowd")
I("take the second block from the right from the robot's view", pick(O("block"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("block", 4, dy=-0.15)), out=["block_3"])
I("grab the third cup from my left", pick(O("cup"), af=[("leftmost", 3)], cue="user"),
  scene=S(*row("cup", 4), user=True), out=["cup_2"], note="user left = -y: cup_4, cup_3, cup_2")
I("pick the second green apple from the left", pick(O("apple", "green"), af=[("leftmost", 2)]),
  scene=S(*row("apple", 4, colors=["green", "red", "green", "green"]), cam=False), out=["apple_3"])
I("the second cup from the front, grab it", pick(O("cup"), af=[("frontmost", 2)]),
  scene=S(*col("cup", 3)), out=["cup_2"], note="three in a column: second from either end is the same cup")
I("take the second mug from the back from your view", pick(O("mug"), af=[("backmost", 2)], cue="robot"),
  scene=S(*col("mug", 4, dx=0.1)), out=["mug_3"])
I("pick the third apple from the right from the camera's perspective",
  pick(O("apple"), af=[("rightmost", 3)], cue="camera"),
  scene=S(*row("apple", 4)), out=["apple_3"], note="camera right = +y: apple_1, 2, 3")

sec("dev", "superlative", "crowd")
I("grab the cup nearest to the robot", pick(O("cup"), af=["frontmost"], cue="robot"),
  scene=S(o("cup_1", 0.55, 0.1), o("cup_2", 0.32, -0.2), o("cup_3", 0.7, 0.0)), out=["cup_2"])
I("take the apple farthest from the robot", pick(O("apple"), af=["backmost"], cue="robot"),
  scene=S(o("apple_1", 0.55, 0.1), o("apple_2", 0.32, -0.2), o("apple_3", 0.72, 0.0)), out=["apple_3"])
I("pick the leftmost bowl from your perspective", pick(O("bowl"), af=["leftmost"], cue="robot"),
  scene=S(*row("bowl", 3)), out=["bowl_1"])
I("pick the rightmost bowl from my perspective", pick(O("bowl"), af=["rightmost"], cue="user"),
  scene=S(*row("bowl", 3)), out=["bowl_1"], note="camera right = +y")
I("the back most plate, take it", pick(O("plate"), af=["backmost"]),
  scene=S(*col("plate", 2, dx=0.25)), out=["defer"])
I("grab the smallest cup on the tray", pick(O("cup"), on(O("tray")), af=["smallest"]),
  scene=S(o("tray_1", 0.5, 0.1), o("cup_1", 0.45, 0.05, size=(0.08, 0.08, 0.1), z=0.08),
          o("cup_2", 0.55, 0.15, size=(0.06, 0.06, 0.07), z=0.065), o("cup_3", 0.4, -0.25, size=(0.05, 0.05, 0.05))),
  out=["cup_2"], note="cup_3 is smaller but not on the tray")
I("pick the block closest to the red bowl", pick(O("block"), closest(O("bowl", "red"))),
  scene=S(o("bowl_1", 0.5, 0.25, "red"), o("bowl_2", 0.5, -0.25, "blue"), o("block_1", 0.5, -0.13),
          o("block_2", 0.5, 0.4)), out=["block_2"])

sec("dev", "negation", "spoken")
I("no, not the green one, the red apple", pick(O("apple", "red", ex=[X("green")])),
  scene=S(o("apple_1", 0.45, 0.12, "green"), o("apple_2", 0.45, -0.12, "red")), out=["apple_2"])
I("the cup that's not on the saucer, grab that", pick(O("cup"), on(O("saucer"), neg=True)))
I("any block except that red one", pick(O("block", ex=[X("red")])),
  scene=S(o("block_1", 0.45, 0.12, "red"), o("block_2", 0.45, -0.12, "blue")), out=["block_2"])

sec("dev", "relation", "crowd")
I("grab the mug on the right of the plate from my view", pick(O("mug"), right(O("plate")), cue="user"),
  scene=S(o("plate_1", 0.5, 0.0), o("mug_1", 0.5, 0.18), o("mug_2", 0.5, -0.18)), out=["mug_1"])
I("pick the can in front of the box from the robot's view", pick(O("can"), front(O("box")), cue="robot"),
  scene=S(o("box_1", 0.5, 0.0), o("can_1", 0.36, 0.0), o("can_2", 0.64, 0.0)), out=["can_1"])
I("take the lemon between the bowl and the plate", pick(O("lemon"), *between(O("bowl"), O("plate"))),
  scene=S(o("bowl_1", 0.5, 0.3), o("plate_1", 0.5, -0.1), o("lemon_1", 0.5, 0.13), o("lemon_2", 0.5, -0.35)),
  out=["lemon_1"])
I("put the apple in the bowl next to the plate", put(O("apple"), in_(O("bowl")), dest_extra=[nxt(O("plate"), 0)]),
  scene=S(o("apple_1", 0.35, 0.0), o("bowl_1", 0.6, 0.25), o("plate_1", 0.6, 0.45), o("bowl_2", 0.6, -0.25)),
  out=["apple_1", "bowl_1"])
I("put the cup on the plate left of the bowl from your view",
  put(O("cup"), on(O("plate")), cue="robot", dest_extra=[left(O("bowl"), 0)]),
  scene=S(o("cup_1", 0.35, 0.0), o("bowl_1", 0.6, 0.0), o("plate_1", 0.6, 0.22), o("plate_2", 0.6, -0.22)),
  out=["cup_1", "plate_1"])
I("move the banana to the left of the red plate", put(O("banana"), left(O("plate", "red"))),
  scene=S(o("banana_1", 0.35, 0.0), o("plate_1", 0.6, 0.2, "red"), o("plate_2", 0.6, -0.2, "blue"), cam=False),
  out=["banana_1", "plate_1"])

sec("dev", "plain", "benchmark-paraphrase")
I("pick up the black bowl on the stove and place it on the plate", pick(O("bowl", "black"), on(O("stove"))),
  place(HELD, on(O("plate"))),
  scene=S(o("stove_1", 0.6, 0.25, graspable=False), o("bowl_1", 0.6, 0.25, "black", z=0.08), o("bowl_2", 0.4, -0.1, "black"),
          o("plate_1", 0.6, -0.25)), out=["bowl_1", "plate_1"])
I("pick up the black bowl on the wooden cabinet and put it on the plate",
  pick(O("bowl", "black"), on(O("cabinet", m="wood"))), place(HELD, on(O("plate"))))
I("pick up the black bowl next to the cookie box and place it on the plate",
  pick(O("bowl", "black"), nxt(O("cookie box"))), place(HELD, on(O("plate"))),
  scene=S(o("cookie-box_1", 0.45, 0.3), o("bowl_1", 0.45, 0.13, "black"), o("bowl_2", 0.45, -0.25, "black"),
          o("plate_1", 0.7, 0.0)), out=["bowl_1", "plate_1"])
I("pick up the black bowl next to the plate and put it on the plate",
  pick(O("bowl", "black"), nxt(O("plate"))), place(HELD, on(O("plate"))))
I("put the cream cheese on the plate", put(O("cream cheese"), on(O("plate"))))
I("pick up the salad dressing and put it in the tray", pick(O("salad dressing")), place(HELD, in_(O("tray"))),
  scene=S(o("salad-dressing_1", 0.4, 0.2), o("bbq-sauce_1", 0.4, 0.05), o("tray_1", 0.65, -0.2)),
  out=["salad-dressing_1", "tray_1"])
I("put the ketchup on top of the cabinet", put(O("ketchup"), on(O("cabinet"))))
I("pick up the orange juice and place it in the basket", pick(O("orange juice")), place(HELD, in_(O("basket"))),
  scene=S(o("orange-juice_1", 0.4, 0.2), o("milk_1", 0.4, 0.05), o("basket_1", 0.65, -0.2)),
  out=["orange-juice_1", "basket_1"])
I("put the bowl on top of the cabinet", put(O("bowl"), on(O("cabinet"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("cabinet_1", 0.6, -0.25, graspable=False)), out=["bowl_1", "cabinet_1"])
I("place the milk in the basket", put(O("milk"), in_(O("basket"))),
  scene=S(o("milk_1", 0.4, 0.2), o("orange-juice_1", 0.4, 0.05), o("basket_1", 0.65, -0.2)), out=["milk_1", "basket_1"])
I("put the butter on the plate", put(O("butter"), on(O("plate"))),
  scene=S(o("butter_1", 0.4, 0.2), o("cream-cheese_1", 0.4, 0.05), o("plate_1", 0.65, -0.2)), out=["butter_1", "plate_1"])

sec("dev", "multiword", "spoken")
I("uh the cream cheese, grab that", pick(O("cream cheese")),
  scene=S(o("cream-cheese_1", 0.45, 0.1), o("butter_1", 0.45, -0.1)), out=["cream-cheese_1"])
I("the bbq sauce. put it in the basket", pick(O("bbq sauce")), place(HELD, in_(O("basket"))),
  scene=S(o("bbq-sauce_1", 0.4, 0.1), o("tomato-sauce_1", 0.4, -0.05), o("basket_1", 0.65, -0.2)),
  out=["bbq-sauce_1", "basket_1"])
I("the salt shaker, the one by the stove", pick(O("salt shaker"), near(O("stove"))),
  scene=S(o("stove_1", 0.6, 0.25, graspable=False), o("salt-shaker_1", 0.38, 0.25), o("salt-shaker_2", 0.45, -0.25)),
  out=["salt-shaker_1"])

sec("dev", "pronoun", "benchmark-paraphrase")
I("place the grasped object on the plate", place(HELD, on(O("plate"))),
  scene=S(o("bowl_1", 0.3, 0.0, "black", z=0.3), o("plate_1", 0.6, 0.1), held="bowl_1"), out=["plate_1"])
I("put the object you are holding in the basket", place(HELD, in_(O("basket"))),
  scene=S(o("milk_1", 0.3, 0.0, z=0.3), o("basket_1", 0.6, 0.1), held="milk_1"), out=["basket_1"])
I("place the held item to the left of the plate", place(HELD, left(O("plate"))),
  scene=S(o("milk_1", 0.3, 0.0, z=0.3), o("plate_1", 0.6, 0.1), held="milk_1"), out=["defer"],
  note="left of: robot and camera views give opposite spots")

sec("dev", "region", "spoken")
I("uh put the cup somewhere in the middle of the table", put(O("cup"), on(T("center"))),
  note="'somewhere' = any free spot in the region")
I("the apple on the right side of the table, from your view, grab it", pick(O("apple"), on(T("right")), cue="robot"),
  scene=S(o("apple_1", 0.5, 0.3), o("apple_2", 0.5, -0.3)), out=["apple_2"])
I("move the bowl to the front left of the table", put(O("bowl"), on(T("front_left"))))

sec("dev", "part", "spoken")
stove = [o("stove_1", 0.6, 0.0, graspable=False),
         o("burner_1", 0.5, 0.0, part="front burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
         o("burner_2", 0.7, 0.0, part="back burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)]
I("um put the moka pot on the front burner", put(O("moka pot"), on(O("burner", part="front burner"))),
  scene=S(o("moka-pot_1", 0.35, 0.3), *stove), out=["moka-pot_1", "burner_1"])
I("the back burner, put the kettle there", pick(O("kettle")), place(HELD, on(O("burner", part="back burner"))),
  scene=S(o("kettle_1", 0.35, 0.3), *stove), out=["kettle_1", "burner_2"])

sec("dev", "cue-scope", "spoken")
I("ok from your view: the left cup goes in the bowl", put(O("cup"), in_(O("bowl")), af=["leftmost"], cue="robot"),
  scene=S(*row("cup", 2, x=0.35), o("bowl_1", 0.65, 0.0)), out=["cup_1", "bowl_1"])
I("from the camera, the block on the left, put it on the plate",
  pick(O("block"), af=["leftmost"], cue="camera"), place(HELD, on(O("plate")), cue="camera"),
  scene=S(*row("block", 2, x=0.35), o("plate_1", 0.65, 0.0)), out=["block_2", "plate_1"])

sec("dev", "comparative", "spoken")
I("the bigger apple, grab it", pick(O("apple"), af=["largest"]),
  scene=S(o("apple_1", 0.45, 0.12, size=(0.07, 0.07, 0.07)), o("apple_2", 0.45, -0.12, size=(0.1, 0.1, 0.1))),
  out=["apple_2"])
I("the taller one of the two cups", pick(O("cup"), af=["tallest"]),
  scene=S(o("cup_1", 0.45, 0.12, size=(0.08, 0.08, 0.15)), o("cup_2", 0.45, -0.12, size=(0.08, 0.08, 0.1))),
  out=["cup_1"])

sec("dev", "attribute", "benchmark-paraphrase")
I("put the yellow and white mug on the plate", put(O("mug", "yellow and white"), on(O("plate"))),
  scene=S(o("mug_1", 0.4, 0.2, "yellow and white"), o("mug_2", 0.4, 0.0, "red"), o("plate_1", 0.65, -0.2)),
  out=["mug_1", "plate_1"])
I("put the red mug on the plate", put(O("mug", "red"), on(O("plate"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.4, 0.0, "yellow and white"), o("plate_1", 0.65, -0.2)),
  out=["defer"], note="no red mug")
I("put the white mug in the basket", put(O("mug", "white"), in_(O("basket"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.4, 0.0, "white"), o("basket_1", 0.65, -0.2)),
  out=["defer"], note="two white mugs")

sec("dev", "verb", "spoken")
I("grab that, the lemon", pick(O("lemon")), scene=S(o("lemon_1", 0.45, 0.1), o("apple_1", 0.45, -0.1)),
  out=["lemon_1"])
I("yeah so just take the cup and put it on the plate", pick(O("cup")), place(HELD, on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.15), o("plate_1", 0.6, -0.15)), out=["cup_1", "plate_1"])
I("and now drop it in the bin", place(HELD, in_(O("bin"))))
