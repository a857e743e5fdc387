"""Dev split, part A: ordinals, superlatives with attributes, middle, plain benchmark tasks."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- ordinals (crowd)
sec("dev", "ordinal", "crowd")
cups4 = row("cup", 4)
I("pick the second cup from the left", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*cups4), out=["defer"], note="robot and camera views disagree")
I("pick the second cup from the left", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*cups4, cam=False), out=["cup_2"])
I("grab the second apple from the right", pick(O("apple"), af=[("rightmost", 2)]),
  scene=S(*row("apple", 3), cam=False), out=["apple_2"])
I("take the third mug from your left", pick(O("mug"), af=[("leftmost", 3)], cue="robot"),
  scene=S(*row("mug", 4)), out=["mug_3"])
I("the third blue block from your right, pick that one up",
  pick(O("block", "blue"), af=[("rightmost", 3)], cue="robot"),
  scene=S(*row("block", 5, colors=["blue", "red", "blue", "blue", "blue"], dy=-0.12)), out=["block_3"],
  note="blue blocks from the robot's right: 5, 4, 3, 1")
I("pick up the third closest yellow block", pick(O("block", "yellow"), af=[("frontmost", 3)]),
  scene=S(*col("block", 4, colors=["yellow"] * 4)), out=["defer"], note="robot vs camera disagree")
I("pick up the third closest yellow block", pick(O("block", "yellow"), af=[("frontmost", 3)]),
  scene=S(*col("block", 4, colors=["yellow", "yellow", "red", "yellow"]), cam=False), out=["block_4"])
I("could you get me the second bowl from my left",
  pick(O("bowl"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("bowl", 3)), out=["bowl_2"], note="my left = camera left; 3 in a row: 2nd is middle either way")
I("second mug from my right please", pick(O("mug"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("mug", 4)), out=["mug_2"], note="user = external camera: its right is robot left (+y): mug_1, mug_2")
I("the first cup on the left, pick it up", pick(O("cup"), af=[("leftmost", 1)]))
I("pick the last bowl", pick(O("bowl"), af=["last"]), scene=S(*row("bowl", 3), cam=False), out=["defer"],
  note="last along an end not named: left or right end both possible")
I("grab the first one", pick(O("object"), af=["first"]))
I("pick up the second to last cup on the right", pick(O("cup"), af=[("rightmost", 2)]),
  note="second to last on the right = second from the right")
I("take the fourth block from the left", pick(O("block"), af=[("leftmost", 4)]),
  scene=S(*row("block", 5, dy=-0.1), cam=False), out=["block_4"])
I("lift the 2nd can from the right", pick(O("can"), af=[("rightmost", 2)]),
  scene=S(*row("can", 3), cam=False), out=["can_2"])
I("pick the second banana from the front", pick(O("banana"), af=[("frontmost", 2)]),
  scene=S(*col("banana", 3, dx=0.1), cam=False), out=["banana_2"])
I("get the second plate from the back", pick(O("plate"), af=[("backmost", 2)]))
I("pick up the second red cup from the left from the robot's view",
  pick(O("cup", "red"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("cup", 4, colors=["red", "blue", "red", "red"])), out=["cup_3"])
I("put the second bowl from the left on the plate",
  put(O("bowl"), on(O("plate")), af=[("leftmost", 2)]))
I("move the third apple from the right into the basket",
  put(O("apple"), in_(O("basket")), af=[("rightmost", 3)]))

sec("dev", "ordinal", "spoken")
I("uh the second one from the left. the cup", pick(O("cup"), af=[("leftmost", 2)]))
I("grab the, um, third mug from the right", pick(O("mug"), af=[("rightmost", 3)]),
  scene=S(*row("mug", 3), cam=False), out=["mug_1"])
I("the second apple from your left, that one", pick(O("apple"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("apple", 4)), out=["apple_2"])

# --------------------------------------------------------------- superlatives with attributes
sec("dev", "superlative", "crowd")
I("Pick up the orange block that is closest to you", pick(O("block", "orange"), af=["frontmost"], cue="robot"),
  scene=S(o("block_1", 0.3, 0.0, "blue"), o("block_2", 0.45, 0.1, "orange"), o("block_3", 0.6, -0.1, "orange")),
  out=["block_2"])
I("pick the blue block closest to the orange block",
  pick(O("block", "blue"), closest(O("block", "orange"))),
  scene=S(o("block_1", 0.4, 0.2, "blue"), o("block_2", 0.4, -0.2, "blue"), o("block_3", 0.45, -0.1, "orange"),
          o("block_4", 0.45, 0.3, "yellow")),
  out=["block_2"], note="yellow block sits next to block_1: the anchor colour must be enforced")
I("the mug on the far left", pick(O("mug"), af=["leftmost"]),
  scene=S(*row("mug", 3), cam=False), out=["mug_1"])
I("grab the rightmost red apple", pick(O("apple", "red"), af=["rightmost"]),
  scene=S(*row("apple", 4, colors=["red", "red", "red", "green"]), cam=False), out=["apple_3"])
I("pick the leftmost green cup from my view", pick(O("cup", "green"), af=["leftmost"], cue="user"),
  scene=S(*row("cup", 3, colors=["green", "green", "red"])), out=["cup_2"],
  note="camera view: left is -y; green cups at y .3 and .1 -> cup_2 is camera-leftmost green")
I("take the front most yellow cube", pick(O("cube", "yellow"), af=["frontmost"]))
I("pick up the bowl nearest the robot", pick(O("bowl"), af=["frontmost"], cue="robot"),
  scene=S(*col("bowl", 3, dx=0.15)), out=["bowl_1"])
I("get the cup closest to me", pick(O("cup"), af=["frontmost"], cue="user"),
  scene=S(*col("cup", 3)), out=["cup_3"], note="me = camera across the table: the farthest from the robot")
I("grab the red block farthest from you", pick(O("block", "red"), af=["backmost"], cue="robot"),
  scene=S(*col("block", 3, colors=["red", "red", "blue"])), out=["block_2"])
I("pick the biggest bowl", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.4, 0.2, size=(0.1, 0.1, 0.05)), o("bowl_2", 0.4, -0.1, size=(0.18, 0.18, 0.08))),
  out=["bowl_2"])
I("take the smallest red apple", pick(O("apple", "red"), af=["smallest"]),
  scene=S(o("apple_1", 0.4, 0.2, "red", size=(0.09, 0.09, 0.09)), o("apple_2", 0.4, 0.0, "red", size=(0.06, 0.06, 0.06)),
          o("apple_3", 0.4, -0.2, "green", size=(0.05, 0.05, 0.05))), out=["apple_2"])
I("pick up the tallest bottle", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.5, 0.1, size=(0.07, 0.07, 0.3)), o("bottle_2", 0.5, -0.1, size=(0.07, 0.07, 0.2))),
  out=["bottle_1"])
I("grab the shortest blue cylinder", pick(O("cylinder", "blue"), af=["shortest"]))
I("pick the lemon closest to the plate", pick(O("lemon"), closest(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("lemon_1", 0.5, 0.16), o("lemon_2", 0.5, -0.3)), out=["lemon_1"])
I("pick the second closest apple to the bowl", pick(O("apple"), closest(O("bowl"), rank=2)),
  scene=S(o("bowl_1", 0.5, 0.3), o("apple_1", 0.5, 0.16), o("apple_2", 0.5, 0.0), o("apple_3", 0.5, -0.2)),
  out=["apple_2"])
I("grab the cup farthest from the red plate", pick(O("cup"), farthest(O("plate", "red"))),
  scene=S(o("plate_1", 0.5, 0.3, "red"), o("plate_2", 0.5, -0.3, "blue"), o("cup_1", 0.45, 0.12), o("cup_2", 0.55, -0.15)),
  out=["cup_2"])
I("pick the yellow block that's nearest to the green block",
  pick(O("block", "yellow"), closest(O("block", "green"))))

sec("dev", "superlative", "spoken")
I("the blue one closest to you, grab it", pick(O("object", "blue"), af=["frontmost"], cue="robot"))
I("get the, uh, biggest apple", pick(O("apple"), af=["largest"]),
  scene=S(o("apple_1", 0.5, 0.1, size=(0.1, 0.1, 0.1)), o("apple_2", 0.5, -0.1, size=(0.07, 0.07, 0.07))),
  out=["apple_1"])

# --------------------------------------------------------------- middle
sec("dev", "middle", "crowd")
I("pick up the middle cup", pick(O("cup"), af=["middle"]), scene=S(*row("cup", 3)), out=["cup_2"])
I("put the middle black bowl on the plate", put(O("bowl", "black"), on(O("plate")), af=["middle"]),
  scene=S(o("bowl_1", 0.4, 0.25, "black"), o("bowl_2", 0.4, 0.05, "black"), o("bowl_3", 0.4, -0.15, "black"),
          o("plate_1", 0.65, -0.2)), out=["bowl_2", "plate_1"])
I("put the middle black bowl on the plate", put(O("bowl", "black"), on(O("plate")), af=["middle"]),
  scene=S(o("bowl_1", 0.35, 0.0, "black"), o("bowl_2", 0.5, 0.2, "black"), o("bowl_3", 0.65, -0.05, "black"),
          o("plate_1", 0.5, -0.3)), out=["defer"],
  note="x order: 1,2,3 (middle = bowl_2); y order: 3,1,2 (middle = bowl_1); spreads comparable")
I("grab the apple in the middle", pick(O("apple"), af=["middle"]),
  scene=S(*row("apple", 3, colors=["red", "green", "red"])), out=["apple_2"])
I("take the block in the middle of the row", pick(O("block"), af=["middle"], un=["row"]),
  note="'row' has no slot")
I("the bowl in the centre, pick it up", pick(O("bowl"), af=["center"]))
I("grab the middle red cup", pick(O("cup", "red"), af=["middle"]),
  scene=S(*row("cup", 4, colors=["red", "red", "blue", "red"])), out=["cup_2"],
  note="red cups at y .3 .1 -.3: middle is cup_2")

# --------------------------------------------------------------- plain benchmark tasks
sec("dev", "plain", "benchmark-paraphrase")
I("put the black bowl on the plate", put(O("bowl", "black"), on(O("plate"))),
  scene=S(o("bowl_1", 0.45, 0.15, "black"), o("plate_1", 0.5, -0.15)), out=["bowl_1", "plate_1"])
I("pick up the black bowl next to the ramekin and place it on the plate",
  pick(O("bowl", "black"), nxt(O("ramekin"))), place(HELD, on(O("plate"))),
  scene=S(o("bowl_1", 0.45, 0.25, "black"), o("ramekin_1", 0.45, 0.38), o("bowl_2", 0.45, -0.1, "black"),
          o("plate_1", 0.65, 0.0)), out=["bowl_1", "plate_1"])
I("pick up the black bowl between the plate and the ramekin and place it on the plate",
  pick(O("bowl", "black"), *between(O("plate"), O("ramekin"))), place(HELD, on(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.3), o("ramekin_1", 0.5, -0.05), o("bowl_1", 0.5, 0.13, "black"),
          o("bowl_2", 0.5, -0.3, "black")), out=["bowl_1", "plate_1"])
I("take the black bowl on the cookie box and put it on the plate",
  pick(O("bowl", "black"), on(O("cookie box"))), place(HELD, on(O("plate"))))
I("pick the alphabet soup and place it in the basket",
  pick(O("alphabet soup")), place(HELD, in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.45, 0.1), o("tomato-sauce_1", 0.45, -0.05), o("basket_1", 0.6, -0.25)),
  out=["alphabet-soup_1", "basket_1"])
I("pick up the cream cheese and put it in the basket", pick(O("cream cheese")), place(HELD, in_(O("basket"))),
  scene=S(o("cream-cheese_1", 0.45, 0.1), o("butter_1", 0.45, -0.05), o("basket_1", 0.6, -0.25)),
  out=["cream-cheese_1", "basket_1"])
I("put the bbq sauce into the basket", put(O("bbq sauce"), in_(O("basket"))),
  scene=S(o("bbq-sauce_1", 0.45, 0.1), o("tomato-sauce_1", 0.45, -0.05), o("basket_1", 0.6, -0.25)),
  out=["bbq-sauce_1", "basket_1"])
I("pick up the salad dressing and place it in the basket", pick(O("salad dressing")), place(HELD, in_(O("basket"))))
I("put the wine bottle on top of the cabinet", put(O("wine bottle"), on(O("cabinet"))))
I("put the bowl on the stove", put(O("bowl"), on(O("stove"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("stove_1", 0.6, -0.15)), out=["bowl_1", "stove_1"])
I("place the cream cheese in the bowl", put(O("cream cheese"), in_(O("bowl"))))
I("put the frying pan on the stove", put(O("frying pan"), on(O("stove"))))
I("pick up the ketchup and put it in the basket", pick(O("ketchup")), place(HELD, in_(O("basket"))),
  scene=S(o("ketchup_1", 0.4, 0.15), o("bbq-sauce_1", 0.4, 0.0), o("basket_1", 0.6, -0.2)),
  out=["ketchup_1", "basket_1"])
I("put the red mug on the left plate", put(O("mug", "red"), on(O("plate")), daf=["leftmost"]),
  note="anchor-free constraints of a place qualify its destination")
I("pick up the milk and drop it in the basket", pick(O("milk")), place(HELD, in_(O("basket"))))
I("place the chocolate pudding on the plate", put(O("chocolate pudding"), on(O("plate"))),
  scene=S(o("chocolate-pudding_1", 0.45, 0.15), o("plate_1", 0.5, -0.15), o("butter_1", 0.4, 0.0)),
  out=["chocolate-pudding_1", "plate_1"])
I("put the orange juice in the basket", put(O("orange juice"), in_(O("basket"))))
I("pick up the tomato sauce and put it into the basket", pick(O("tomato sauce")), place(HELD, in_(O("basket"))),
  scene=S(o("tomato-sauce_1", 0.45, 0.1), o("bbq-sauce_1", 0.45, -0.05), o("basket_1", 0.6, -0.25)),
  out=["tomato-sauce_1", "basket_1"])
I("put the butter in the basket", put(O("butter"), in_(O("basket"))))
I("put the white mug on the plate", put(O("mug", "white"), on(O("plate"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.4, 0.0, "red"), o("plate_1", 0.6, -0.2)),
  out=["mug_1", "plate_1"])
I("put the yellow and white mug in the microwave", put(O("mug", "yellow and white"), in_(O("microwave"))))
