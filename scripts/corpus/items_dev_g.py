"""Dev split, part G: more fragments, typed chat and benchmark paraphrases."""
# flake8: noqa
from build import I, sec
from kit import *

sec("dev", "ordinal", "typed")
I("pick the 3rd cup from the left", pick(O("cup"), af=[("leftmost", 3)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_3"])
I("grab the 2nd bowl frm the right from ur side", pick(O("bowl"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("bowl", 3)), out=["bowl_2"])
I("take the second-closest mug", pick(O("mug"), af=[("frontmost", 2)]),
  scene=S(*col("mug", 3), cam=False), out=["mug_2"])

sec("dev", "superlative", "typed")
I("grab the farthest cup", pick(O("cup"), af=["backmost"]), scene=S(*col("cup", 3), cam=False), out=["cup_3"])
I("pick the closest apple to the bowl", pick(O("apple"), closest(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0), o("apple_1", 0.5, 0.15), o("apple_2", 0.5, -0.35)), out=["apple_1"])
I("take the biggest one", pick(O("object"), af=["largest"]))

sec("dev", "negation", "typed")
I("grab the apple not the pear", pick(O("apple", ex=[O("pear")])),
  scene=S(o("apple_1", 0.45, 0.12), o("pear_1", 0.45, -0.12)), out=["apple_1"])
I("pick the cup that is not next to the bowl", pick(O("cup"), nxt(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.25), o("cup_1", 0.5, 0.12), o("cup_2", 0.45, -0.25)), out=["cup_2"])

sec("dev", "exclusion", "typed")
I("any bowl but the white 1", pick(O("bowl", ex=[X("white")])),
  scene=S(o("bowl_1", 0.45, 0.12, "white"), o("bowl_2", 0.45, -0.12, "black")), out=["bowl_2"])

sec("dev", "coordination", "typed")
I("put the apple n the banana in the bowl", put(O("apple"), in_(O("bowl"))), put(O("banana"), in_(O("bowl"))))
I("put the milk in the basket and the butter on the plate", put(O("milk"), in_(O("basket"))),
  put(O("butter"), on(O("plate"))),
  scene=S(o("milk_1", 0.4, 0.2), o("butter_1", 0.4, -0.05), o("basket_1", 0.65, 0.15), o("plate_1", 0.65, -0.2)),
  out=["milk_1", "basket_1", "butter_1", "plate_1"])

sec("dev", "plural", "crowd")
I("put the two lemons on the plate", pick(O("lemon", n=2)), place(HELD, on(O("plate"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lemon_2", 0.4, 0.0), o("plate_1", 0.65, -0.1)),
  out=[["lemon_1", "lemon_2"], "plate_1"] * 2)
I("move all the mugs into the basket", pick(O("mug", n="all")), place(HELD, in_(O("basket"))))

sec("dev", "ellipsis", "spoken")
I("the cup goes on the plate and the spoon, uh, to its left", put(O("cup"), on(O("plate"))), pick(O("spoon")),
  place(HELD, left(DEST)))
I("put the apple in the bowl. the orange too", put(O("apple"), in_(O("bowl"))), pick(O("orange")),
  place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("orange_1", 0.35, -0.2, "orange"), o("bowl_1", 0.65, 0.0)),
  out=["apple_1", "bowl_1", "orange_1", "bowl_1"])

sec("dev", "region", "typed")
I("put the cup in the middle of the table pls", put(O("cup"), on(T("center"))))
I("grab the bowl on the left side of the table from ur view", pick(O("bowl"), on(T("left")), cue="robot"),
  scene=S(o("bowl_1", 0.5, 0.3), o("bowl_2", 0.5, -0.3)), out=["bowl_1"])

sec("dev", "part", "typed")
I("put the bowl in the top drawer", put(O("bowl"), in_(O("drawer", part="top drawer"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("cabinet_1", 0.6, -0.25, graspable=False),
          o("drawer_1", 0.6, -0.25, part="top drawer", part_of="cabinet_1", z=0.33, graspable=False, receptacle=True),
          o("drawer_2", 0.6, -0.25, part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
            receptacle=True)), out=["bowl_1", "drawer_1"])
I("pick the book up and put it in the caddy's back compartment", pick(O("book")),
  place(HELD, in_(O("compartment", part="back compartment", of=O("caddy")))))

sec("dev", "pronoun", "typed")
I("put it in the basket pls", place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.3, 0.0, z=0.3), o("basket_1", 0.6, 0.1), held="apple_1"), out=["basket_1"])
I("drop what ur holding on the tray", place(HELD, on(O("tray"))))

sec("dev", "frame-conflict", "typed")
I("pick the can on my left from ur view", pick(O("can"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*row("can", 2)), out=["defer"])

sec("dev", "comparative", "typed")
I("grab the bigger mug", pick(O("mug"), af=["largest"]),
  scene=S(o("mug_1", 0.45, 0.12, size=(0.12, 0.12, 0.12)), o("mug_2", 0.45, -0.12, size=(0.08, 0.08, 0.09))),
  out=["mug_1"])
I("pick the cup taller than the mug", pick(O("cup"), A("taller_than", O("mug"))))

sec("dev", "multiword", "typed")
I("grab the cream cheese box", pick(O("cream cheese box")),
  scene=S(o("cream-cheese-box_1", 0.45, 0.1), o("cookie-box_1", 0.45, -0.1)), out=["cream-cheese-box_1"])
I("put the tomato sauce next to the ketchup", put(O("tomato sauce"), nxt(O("ketchup"))))

sec("dev", "middle", "typed")
I("pick the middle apple", pick(O("apple"), af=["middle"]), scene=S(*row("apple", 3)), out=["apple_2"])
I("grab the middle block", pick(O("block"), af=["middle"]),
  scene=S(*row("block", 4)), out=["defer"], note="four in a row: no single middle")

sec("dev", "other", "typed")
I("put the red apple in the bowl and the other apple on the plate", put(O("apple", "red"), in_(O("bowl"))),
  put(O("apple", other=True), on(O("plate"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("apple_2", 0.35, -0.2, "green"), o("bowl_1", 0.65, 0.2),
          o("plate_1", 0.65, -0.2)), out=["apple_1", "bowl_1", "apple_2", "plate_1"])

sec("dev", "verb-unsupported", "typed")
I("opn the drawer", err=True)
I("turn the mug upside down", err=True)

sec("dev", "unparsed", "typed")
I("grab the cup w the lid", pick(O("cup"), un=["lid"]),
  scene=S(o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)), out=["defer"])
I("pick the soggy cracker", pick(O("cracker"), un=["soggy"]))

sec("dev", "plain", "crowd")
I("put the lemon in the bowl", put(O("lemon"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.15), o("lime_1", 0.4, -0.05), o("bowl_1", 0.65, -0.15)), out=["lemon_1", "bowl_1"])
I("pick up the carrot", pick(O("carrot")), scene=S(o("carrot_1", 0.45, 0.1), o("banana_1", 0.45, -0.1)),
  out=["carrot_1"])
I("place the tomato on the plate", put(O("tomato"), on(O("plate"))),
  scene=S(o("tomato_1", 0.4, 0.15, "red"), o("plate_1", 0.6, -0.15)), out=["tomato_1", "plate_1"])
