"""Dev split, part E: more spoken and typed voices, and the smaller classes filled up."""
# flake8: noqa
from build import I, sec
from kit import *

sec("dev", "coordination", "spoken")
I("ok put the apple in the bowl, and uh the banana too", put(O("apple"), in_(O("bowl"))),
  pick(O("banana")), place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.4, 0.2), o("banana_1", 0.4, -0.05), o("bowl_1", 0.65, -0.2)),
  out=["apple_1", "bowl_1", "banana_1", "bowl_1"])
I("grab the lemon and the lime and drop them in the basket",
  put(O("lemon"), in_(O("basket"))), put(O("lime"), in_(O("basket"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lime_1", 0.4, -0.05), o("basket_1", 0.65, -0.2)),
  out=["lemon_1", "basket_1", "lime_1", "basket_1"])
I("put the mug on the tray. then the cup on the tray too", put(O("mug"), on(O("tray"))),
  put(O("cup"), on(O("tray"))), note="the tray is named again: an ordinary anchor")

sec("dev", "coordination", "benchmark-paraphrase")
I("put the red mug on the left plate and the white mug on the right plate",
  put(O("mug", "red"), on(O("plate")), daf=["leftmost"]), put(O("mug", "white"), on(O("plate")), daf=["rightmost"]),
  scene=S(o("mug_1", 0.35, 0.1, "red"), o("mug_2", 0.35, -0.1, "white"), o("plate_1", 0.65, 0.25),
          o("plate_2", 0.65, -0.25), cam=False), out=["mug_1", "plate_1", "mug_2", "plate_2"])
I("put the red mug on the left plate and the white mug on the right plate",
  put(O("mug", "red"), on(O("plate")), daf=["leftmost"]), put(O("mug", "white"), on(O("plate")), daf=["rightmost"]),
  scene=S(o("mug_1", 0.35, 0.1, "red"), o("mug_2", 0.35, -0.1, "white"), o("plate_1", 0.65, 0.25),
          o("plate_2", 0.65, -0.25)), out=["defer"], note="left plate: robot and camera views disagree")
I("pick up the milk and the orange juice and place them in the basket",
  put(O("milk"), in_(O("basket"))), put(O("orange juice"), in_(O("basket"))))
I("put the ketchup and the tomato sauce into the basket",
  put(O("ketchup"), in_(O("basket"))), put(O("tomato sauce"), in_(O("basket"))),
  scene=S(o("ketchup_1", 0.4, 0.25), o("tomato-sauce_1", 0.4, 0.05), o("bbq-sauce_1", 0.4, -0.1),
          o("basket_1", 0.65, -0.2)), out=["ketchup_1", "basket_1", "tomato-sauce_1", "basket_1"])

sec("dev", "plural", "spoken")
I("um both the cups, put them on the tray", pick(O("cup", n=2)), place(HELD, on(O("tray"))))
I("all the bananas go in the bowl", pick(O("banana", n="all")), place(HELD, in_(O("bowl"))),
  note="'go' = place; the plural subject is the object",
  scene=S(o("banana_1", 0.4, 0.25), o("banana_2", 0.4, 0.05), o("bowl_1", 0.65, -0.2)),
  out=[["banana_1", "banana_2"], "bowl_1", ["banana_1", "banana_2"], "bowl_1"])
I("put all the green blocks in the box", pick(O("block", "green", n="all")), place(HELD, in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.25, "green"), o("block_2", 0.4, 0.05, "red"), o("block_3", 0.45, -0.1, "green"),
          o("block_4", 0.35, -0.25, "green"), o("box_1", 0.65, 0.0, size=(0.2, 0.2, 0.1))),
  out=[["block_1", "block_3", "block_4"], "box_1"] * 3)
I("put the two red cups in the bin", pick(O("cup", "red", n=2)), place(HELD, in_(O("bin"))),
  scene=S(o("cup_1", 0.4, 0.25, "red"), o("cup_2", 0.4, 0.05, "blue"), o("bin_1", 0.65, -0.2, size=(0.25, 0.25, 0.2))),
  out=["defer"], note="one red cup for 'the two red cups'")

sec("dev", "ellipsis", "crowd")
I("put the cup on the plate, and the saucer behind it", put(O("cup"), on(O("plate"))),
  pick(O("saucer")), place(HELD, behind(DEST)),
  note="'behind it' right after a place: the previous destination")
I("move the apple to the bowl and the pear to the left of it", put(O("apple"), in_(O("bowl"))),
  pick(O("pear")), place(HELD, left(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("pear_1", 0.35, -0.2), o("bowl_1", 0.6, 0.0), cam=False),
  out=["apple_1", "bowl_1", "pear_1", ["bowl_1", "apple_1"]],
  note="'it' = the bowl or the apple now in it: either anchor is the same place")
I("place the spoon next to the plate and the fork on its other side", put(O("spoon"), nxt(O("plate"))),
  pick(O("fork")), place(HELD, nxt(DEST), un=["other side"]),
  note="'its other side' has no slot")

sec("dev", "pronoun", "spoken")
I("take it to the basket", place(HELD, in_(O("basket"))),
  scene=S(o("lemon_1", 0.3, 0.0, z=0.3), o("basket_1", 0.6, 0.1), held="lemon_1"), out=["basket_1"])
I("that one you've got, drop it on the plate", place(HELD, on(O("plate"))))
I("now put what you have in your hand into the bowl", place(HELD, in_(O("bowl"))),
  scene=S(*[o("cup_1", 0.3, 0.0, z=0.3), o("bowl_1", 0.55, -0.15)], held="cup_1"), out=["bowl_1"])
I("put it down", err=True, note="no destination said")

sec("dev", "cue-scope", "benchmark-paraphrase")
I("looking from the camera, put the left bowl on the plate and the right bowl on the stove",
  put(O("bowl"), on(O("plate")), af=["leftmost"], cue="camera"),
  put(O("bowl"), on(O("stove")), af=["rightmost"], cue="camera"),
  scene=S(*row("bowl", 2, x=0.4, y0=0.2, dy=-0.4), o("plate_1", 0.7, 0.0), o("stove_1", 0.7, -0.3)),
  out=["bowl_2", "plate_1", "bowl_1", "stove_1"],
  note="camera left = -y: bowl_2; once it sits on the plate (y 0) bowl_1 is still the camera's rightmost")
I("from my perspective, grab the mug behind the kettle", pick(O("mug"), behind(O("kettle")), cue="user"))
I("in your frame, move the cup to the right of the plate", put(O("cup"), right(O("plate")), cue="robot"))

sec("dev", "frame-conflict", "spoken")
I("grab the cup on my left from where you stand", pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]),
  note="two cues in one phrase: clarify", scene=S(*row("cup", 2)), out=["defer"])
I("take the block to my left of the can, as the robot sees it",
  pick(O("block"), left(O("can")), conflict=["user", "robot"]))

sec("dev", "comparative", "benchmark-paraphrase")
I("put the larger of the two bowls on the tray", put(O("bowl"), on(O("tray")), af=["largest"]),
  scene=S(o("bowl_1", 0.4, 0.2, size=(0.18, 0.18, 0.08)), o("bowl_2", 0.4, -0.1, size=(0.1, 0.1, 0.05)),
          o("tray_1", 0.65, 0.0)), out=["bowl_1", "tray_1"])
I("pick up the shorter bottle and put it in the basket", pick(O("bottle"), af=["shortest"]),
  place(HELD, in_(O("basket"))))
I("grab the mug that is taller than the glass", pick(O("mug"), A("taller_than", O("glass"))))

sec("dev", "multiword", "benchmark-paraphrase")
I("put the chocolate pudding to the left of the plate", put(O("chocolate pudding"), left(O("plate"))))
I("put the pepper shaker next to the salt shaker", put(O("pepper shaker"), nxt(O("salt shaker"))),
  scene=S(o("pepper-shaker_1", 0.4, 0.2), o("salt-shaker_1", 0.55, -0.15), o("bell-pepper_1", 0.4, -0.05, "red")),
  out=["pepper-shaker_1", "salt-shaker_1"])
I("place the cream cheese box on the cookie box", put(O("cream cheese box"), on(O("cookie box"))))
I("grab the tomato sauce", pick(O("tomato sauce")),
  scene=S(o("tomato-sauce_1", 0.45, 0.1), o("tomato_1", 0.45, -0.1, "red")), out=["tomato-sauce_1"])
I("pick up the alphabet soup", pick(O("alphabet soup")),
  scene=S(o("alphabet-soup_1", 0.45, 0.1), o("alphabet-soup_2", 0.45, -0.1)), out=["defer"], note="two soups")

sec("dev", "unparsed", "spoken")
I("grab the cup, the one that's kinda tilted", pick(O("cup"), un=["kinda tilted"]),
  scene=S(*[o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)]), out=["defer"])
I("the mug with the chip on the rim, pick that", pick(O("mug"), un=["chip on the rim"]))
I("put the apple on the plate, the clean one", put(O("apple"), on(O("plate")), dun=["clean"]),
  note="'the clean one' qualifies the plate")

sec("dev", "unparsed", "benchmark-paraphrase")
I("put the bowl upside down on the plate", put(O("bowl"), on(O("plate")), dun=["upside down"]),
  note="a manner of placing the program cannot carry")
I("put the mug on the plate with the handle facing left", put(O("mug"), on(O("plate")), dun=["handle facing left"]))
I("place the bottle halfway into the basket", put(O("bottle"), in_(O("basket")), dun=["halfway"]))

sec("dev", "verb-unsupported", "spoken")
I("can you open the microwave for me", err=True)
I("uh turn the stove on", err=True)
I("wipe down the plate please", err=True)
I("shake the bottle", err=True, scene=S(o("bottle_1", 0.5, 0.0)), out=["defer"])

sec("dev", "middle", "benchmark-paraphrase")
I("pick up the middle bowl and put it on the stove", pick(O("bowl"), af=["middle"]), place(HELD, on(O("stove"))),
  scene=S(*row("bowl", 3, x=0.4), o("stove_1", 0.7, 0.0)), out=["bowl_2", "stove_1"])
I("put the cup in the middle onto the tray", put(O("cup"), on(O("tray")), af=["middle"]))
I("put the middle mug on the middle plate", pick(O("mug"), af=["middle"]), place(HELD, on(O("plate")), af=["middle"]))

sec("dev", "other", "spoken")
I("not that bowl, the other one", pick(O("bowl", other=True)),
  note="'not that bowl' points at an earlier referent: 'other' says it; no description to exclude")

sec("dev", "exclusion", "crowd")
I("get me any mug that's not red", pick(O("mug", ex=[X("red")])))
I("pick up a block that isn't blue or green", pick(O("block", ex=[X("blue"), X("green")])),
  scene=S(o("block_1", 0.4, 0.2, "blue"), o("block_2", 0.4, 0.0, "green"), o("block_3", 0.4, -0.2, "yellow")),
  out=["block_3"])
I("grab every cup except the white one", pick(O("cup", n="all", ex=[X("white")])))

sec("dev", "typo", "typed")
I("plz put teh mug on the plaet", put(O("mug"), on(O("plate"))))
I("grab the secnod cup from the left", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 3), cam=False), out=["cup_2"])
I("pick the bowl thats not black", pick(O("bowl", ex=[X("black")])))
I("put the alphabt soup in the baskt", put(O("alphabet soup"), in_(O("basket"))))
I("grab the rigthmost apple", pick(O("apple"), af=["rightmost"]))
I("put the yelow and white mug in teh microwave", put(O("mug", "yellow and white"), in_(O("microwave"))))

sec("dev", "politeness", "typed")
I("hey robot, could u grab the red apple pls", pick(O("apple", "red")))
I("pls put the bowl on the plate thx", put(O("bowl"), on(O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.15), o("plate_1", 0.6, -0.15)), out=["bowl_1", "plate_1"])
I("would you be so kind as to place the lemon in the bowl", put(O("lemon"), in_(O("bowl"))))
I("thanks! now put the banana on the plate please", put(O("banana"), on(O("plate"))))
