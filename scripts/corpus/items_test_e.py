"""Test split, part E (held out): the thin classes filled up in the test-only voices."""
# flake8: noqa
from build import I, sec
from kit import *

sec("test", "exclusion", "formal")
I("Retrieve any cup with the exception of the green one.", pick(O("cup", ex=[X("green")])),
  scene=S(o("cup_1", 0.45, 0.12, "green"), o("cup_2", 0.45, -0.12, "white")), out=["cup_2"])
I("Select a fruit other than the apple.", pick(O("fruit", ex=[O("apple")])))

sec("test", "exclusion", "terse")
I("bowl, any but black", pick(O("bowl", ex=[X("black")])),
  scene=S(o("bowl_1", 0.45, 0.2, "black"), o("bowl_2", 0.45, 0.0, "red"), o("bowl_3", 0.45, -0.2, "white")),
  out=["defer"], note="two bowls are not black")
I("block not blue. grab", pick(O("block", ex=[X("blue")])),
  scene=S(o("block_1", 0.45, 0.12, "blue"), o("block_2", 0.45, -0.12, "orange")), out=["block_2"])

sec("test", "other", "formal")
I("Place the red cup on the tray, and subsequently the other cup in the basket.",
  put(O("cup", "red"), on(O("tray"))), put(O("cup", other=True), in_(O("basket"))),
  scene=S(o("cup_1", 0.35, 0.2, "red"), o("cup_2", 0.35, -0.2, "blue"), o("tray_1", 0.65, 0.2), o("basket_1", 0.65, -0.2)),
  out=["cup_1", "tray_1", "cup_2", "basket_1"])

sec("test", "other", "non-native")
I("first put the green apple in bowl, after put the other apple in the basket",
  put(O("apple", "green"), in_(O("bowl"))), put(O("apple", other=True), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.2, "green"), o("apple_2", 0.35, -0.2, "red"), o("bowl_1", 0.65, 0.2),
          o("basket_1", 0.65, -0.2)), out=["apple_1", "bowl_1", "apple_2", "basket_1"])
I("put the mug on the plate and the other one also on plate",
  put(O("mug"), on(O("plate"))), put(O("mug", other=True), on(O("plate"))),
  scene=S(o("mug_1", 0.35, 0.2), o("mug_2", 0.35, -0.2), o("plate_1", 0.65, 0.0)), out=["defer"],
  note="'the mug' with two mugs: the first pick is ambiguous")

sec("test", "frame-conflict", "formal")
I("From my perspective, pick the leftmost cup as viewed by the robot.",
  pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]), scene=S(*row("cup", 3)), out=["defer"])
I("Take the block to the right of the plate, in the camera's frame, from your own view.",
  pick(O("block"), right(O("plate")), conflict=["camera", "robot"]),
  scene=S(o("plate_1", 0.5, 0.0), o("block_1", 0.5, 0.16), o("block_2", 0.5, -0.16)), out=["defer"])

sec("test", "frame-conflict", "non-native")
I("take the cup on my left side but for you the left", pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*row("cup", 2)), out=["defer"])

sec("test", "ellipsis", "formal")
I("Place the bowl on the tray, then position the spoon to its left.", put(O("bowl"), on(O("tray"))),
  pick(O("spoon")), place(HELD, left(DEST)),
  scene=S(o("bowl_1", 0.35, 0.2), o("spoon_1", 0.35, -0.2), o("tray_1", 0.65, 0.0), cam=False),
  out=["bowl_1", "tray_1", "spoon_1", ["tray_1", "bowl_1"]], note="'its' = the tray or the bowl now on it")

sec("test", "ellipsis", "non-native")
I("put apple in the bowl and also the pear same", put(O("apple"), in_(O("bowl"))), pick(O("pear")),
  place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("pear_1", 0.35, -0.2), o("bowl_1", 0.65, 0.0)),
  out=["apple_1", "bowl_1", "pear_1", "bowl_1"], note="'same' = the same destination")

sec("test", "region", "formal")
I("Position the vase at the centre of the table.", put(O("vase"), on(T("center"))))
I("Remove the cup located on the left side of the table, as seen from the robot.",
  pick(O("cup"), on(T("left")), cue="robot"),
  scene=S(o("cup_1", 0.5, 0.3), o("cup_2", 0.5, -0.3)), out=["cup_1"], note="'remove' = take away: pick")

sec("test", "region", "terse")
I("bowl to table center", put(O("bowl"), on(T("center"))))
I("mug, back left corner", put(O("mug"), on(T("back_left"))))

sec("test", "comparative", "non-native")
I("take the bowl which is more big than the plate", pick(O("bowl"), A("larger_than", O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.2, size=(0.1, 0.1, 0.05)), o("bowl_2", 0.4, -0.1, size=(0.24, 0.24, 0.09)),
          o("plate_1", 0.65, 0.0)), out=["bowl_2"])
I("give me the more small cup of the two", pick(O("cup"), af=["smallest"]),
  scene=S(o("cup_1", 0.45, 0.12, size=(0.08, 0.08, 0.1)), o("cup_2", 0.45, -0.12, size=(0.05, 0.05, 0.06))),
  out=["cup_2"])

sec("test", "multiword", "formal")
I("Kindly place the pepper shaker beside the salt shaker.", put(O("pepper shaker"), nxt(O("salt shaker"))),
  scene=S(o("pepper-shaker_1", 0.35, 0.2), o("salt-shaker_1", 0.6, -0.15), o("bell-pepper_1", 0.35, -0.05, "green")),
  out=["pepper-shaker_1", "salt-shaker_1"])
I("Retrieve the tomato sauce rather than the ketchup.", pick(O("tomato sauce", ex=[O("ketchup")])),
  scene=S(o("tomato-sauce_1", 0.45, 0.12), o("ketchup_1", 0.45, -0.12)), out=["tomato-sauce_1"])

sec("test", "middle", "formal")
I("Pick up the bowl situated in the middle.", pick(O("bowl"), af=["middle"]), scene=S(*row("bowl", 3)), out=["bowl_2"])

sec("test", "plural", "formal")
I("Place both of the red blocks in the box.", pick(O("block", "red", n=2)), place(HELD, in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "red"), o("block_3", 0.4, -0.2, "red"),
          o("box_1", 0.65, 0.0, size=(0.2, 0.2, 0.1))), out=["defer"], note="three red blocks for 'both'")

sec("test", "pronoun", "formal")
I("Deposit the object currently held in the basket.", place(HELD, in_(O("basket"))),
  scene=S(o("lemon_1", 0.3, 0.0, z=0.3), o("basket_1", 0.6, 0.1), held="lemon_1"), out=["basket_1"])

sec("test", "unparsed", "non-native")
I("take the cup which has a crack", pick(O("cup"), un=["crack"]),
  scene=S(o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)), out=["defer"])

sec("test", "verb-unsupported", "terse")
I("drawer. open", err=True)
