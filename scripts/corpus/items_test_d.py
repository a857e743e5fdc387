"""Test split, part D (held out): voices that dev never uses: terse telegraphic commands,
non-native phrasing, formal written requests."""
# flake8: noqa
from build import I, sec
from kit import *

sec("test", "plain", "terse")
I("cup to plate", put(O("cup"), on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.15), o("plate_1", 0.6, -0.15)), out=["cup_1", "plate_1"])
I("apple, bowl. go", put(O("apple"), in_(O("bowl"))), note="'go' = do it")
I("red block onto blue block", put(O("block", "red"), on(O("block", "blue"))),
  scene=S(o("block_1", 0.4, 0.15, "red"), o("block_2", 0.55, -0.15, "blue")), out=["block_1", "block_2"])
I("lemon in basket", put(O("lemon"), in_(O("basket"))),
  scene=S(o("lemon_1", 0.4, 0.15), o("basket_1", 0.6, -0.15)), out=["lemon_1", "basket_1"])

sec("test", "ordinal", "terse")
I("second cup, left", pick(O("cup"), af=[("leftmost", 2)]), scene=S(*row("cup", 3), cam=False), out=["cup_2"])
I("mug three from right. grab", pick(O("mug"), af=[("rightmost", 3)]),
  scene=S(*row("mug", 4), cam=False), out=["mug_2"])

sec("test", "superlative", "terse")
I("leftmost bowl to stove", put(O("bowl"), on(O("stove")), af=["leftmost"]),
  scene=S(*row("bowl", 2, x=0.35), o("stove_1", 0.7, 0.0), cam=False), out=["bowl_1", "stove_1"])
I("biggest apple. basket", put(O("apple"), in_(O("basket")), af=["largest"]),
  scene=S(o("apple_1", 0.4, 0.2, size=(0.1, 0.1, 0.1)), o("apple_2", 0.4, 0.0, size=(0.07, 0.07, 0.07)),
          o("basket_1", 0.65, -0.2)), out=["apple_1", "basket_1"])

sec("test", "negation", "terse")
I("cup, not red", pick(O("cup", ex=[X("red")])),
  scene=S(o("cup_1", 0.45, 0.12, "red"), o("cup_2", 0.45, -0.12, "white")), out=["cup_2"])

sec("test", "coordination", "terse")
I("soup and cream cheese, basket", put(O("soup"), in_(O("basket"))), put(O("cream cheese"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2), o("cream-cheese_1", 0.4, 0.0), o("basket_1", 0.65, -0.2)),
  out=["alphabet-soup_1", "basket_1", "cream-cheese_1", "basket_1"])

sec("test", "plain", "non-native")
I("please you take the red cup and put on plate", pick(O("cup", "red")), place(HELD, on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.15, "red"), o("cup_2", 0.4, -0.05, "blue"), o("plate_1", 0.65, -0.2)),
  out=["cup_1", "plate_1"])
I("the banana, you put it inside of bowl", pick(O("banana")), place(HELD, in_(O("bowl"))),
  scene=S(o("banana_1", 0.4, 0.15), o("bowl_1", 0.6, -0.15)), out=["banana_1", "bowl_1"])
I("make the apple go to the plate", put(O("apple"), on(O("plate"))), note="'make ... go to' = place")

sec("test", "ordinal", "non-native")
I("take the cup which is second from left side", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_2"])
I("pick the bowl which is number three from the right side", pick(O("bowl"), af=[("rightmost", 3)]),
  scene=S(*row("bowl", 3), cam=False), out=["bowl_1"])

sec("test", "relation", "non-native")
I("give me the apple which is near to the bowl", pick(O("apple"), near(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.2), o("apple_1", 0.5, 0.07), o("apple_2", 0.45, -0.35)), out=["apple_1"])
I("take the cup what is on left of the plate for you", pick(O("cup"), left(O("plate")), cue="robot"),
  scene=S(o("plate_1", 0.5, 0.0), o("cup_1", 0.5, 0.17), o("cup_2", 0.5, -0.17)), out=["cup_1"],
  note="'for you' here names the robot's view, not politeness")

sec("test", "negation", "non-native")
I("take the block which is not red color", pick(O("block", ex=[X("red")])),
  scene=S(o("block_1", 0.45, 0.12, "red"), o("block_2", 0.45, -0.12, "yellow")), out=["block_2"])

sec("test", "plural", "non-native")
I("put the both apple in the basket", pick(O("apple", n=2)), place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("basket_1", 0.65, -0.1)),
  out=[["apple_1", "apple_2"], "basket_1"] * 2)

sec("test", "superlative", "non-native")
I("take the most near cup to you", pick(O("cup"), af=["frontmost"], cue="robot"),
  scene=S(*col("cup", 3)), out=["cup_1"])

sec("test", "plain", "formal")
I("Kindly transfer the ceramic bowl onto the tray.", put(O("bowl", m="ceramic"), on(O("tray"))),
  scene=S(o("bowl_1", 0.4, 0.2, material="ceramic"), o("bowl_2", 0.4, 0.0, material="plastic"), o("tray_1", 0.65, -0.2)),
  out=["bowl_1", "tray_1"])
I("Please retrieve the bottle of ketchup.", pick(O("ketchup")), note="'the bottle of ketchup' = the ketchup",
  scene=S(o("ketchup_1", 0.45, 0.1), o("bbq-sauce_1", 0.45, -0.1)), out=["ketchup_1"])
I("The robot should place the mug inside the basket.", put(O("mug"), in_(O("basket"))),
  scene=S(o("mug_1", 0.4, 0.15), o("basket_1", 0.65, -0.15)), out=["mug_1", "basket_1"])

sec("test", "ordinal", "formal")
I("Select the second plate counted from the robot's left.", pick(O("plate"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("plate", 3, dy=-0.25)), out=["plate_2"])

sec("test", "negation", "formal")
I("Pick up the bowl that is not located on the plate.", pick(O("bowl"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.2), o("bowl_1", 0.5, 0.2, z=0.05), o("bowl_2", 0.4, -0.2)), out=["bowl_2"])

sec("test", "part", "formal")
I("Deposit the spoon in the upper drawer of the cabinet.",
  put(O("spoon"), in_(O("drawer", part="upper drawer", of=O("cabinet")))),
  note="'upper drawer' as said: a scene part named 'top drawer' is for the matcher")

sec("test", "comparative", "formal")
I("Retrieve whichever of the two bottles is taller.", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.15, size=(0.07, 0.07, 0.18)), o("bottle_2", 0.45, -0.15, size=(0.07, 0.07, 0.27))),
  out=["bottle_2"])

sec("test", "cue-scope", "formal")
I("From the camera's perspective, move the leftmost cup to the plate.",
  put(O("cup"), on(O("plate")), af=["leftmost"], cue="camera"),
  scene=S(*row("cup", 3, x=0.35), o("plate_1", 0.7, 0.0)), out=["cup_3", "plate_1"])

sec("test", "verb-unsupported", "formal")
I("Please ensure the stove is switched off.", err=True)
I("Open the microwave door and leave it open.", err=True)

sec("test", "unparsed", "formal")
I("Pick up the mug that was used this morning.", pick(O("mug"), un=["used this morning"]),
  scene=S(o("mug_1", 0.45, 0.12), o("mug_2", 0.45, -0.12)), out=["defer"])
