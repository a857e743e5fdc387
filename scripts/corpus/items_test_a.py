"""Test split, part A (held out: no parser or grounding change is tuned on it).

Phrasings and voices kept out of dev: ordinals said as numbers and counted from an end,
spoken superlatives, typed negation, three-object coordination, crowd plurals, spoken
ellipsis and regions, crowd parts, other LIBERO-style scenes (study, living room)."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- ordinals, new phrasings
sec("test", "ordinal", "typed")
I("grab cup number two from the left", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_2"])
I("take the 3rd bowl counting from the right", pick(O("bowl"), af=[("rightmost", 3)]),
  scene=S(*row("bowl", 4), cam=False), out=["bowl_2"], note="from the robot's right: 4, 3, 2")
I("pick the 2nd red block from ur left", pick(O("block", "red"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("block", 5, dy=-0.12, colors=["blue", "red", "red", "green", "red"])), out=["block_3"])
I("second apple from the front pls", pick(O("apple"), af=[("frontmost", 2)]),
  scene=S(*col("apple", 3), cam=False), out=["apple_2"])
I("grab the third can from the back", pick(O("can"), af=[("backmost", 3)]),
  scene=S(*col("can", 4, dx=0.1), cam=False), out=["can_2"], note="from the back: 4, 3, 2")
I("the 2nd mug from my right, get it", pick(O("mug"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("mug", 4), user=True), out=["mug_2"], note="user across the table: user right = +y: mug_1, mug_2")
I("pick up the last apple on the right", pick(O("apple"), af=["rightmost"]),
  scene=S(*row("apple", 3), cam=False), out=["apple_3"], note="'last ... on the right' = rightmost")
I("take the first bowl", pick(O("bowl"), af=["first"]), scene=S(*row("bowl", 3), cam=False), out=["defer"],
  note="first from which end?")
I("pick up the second-to-last cup from the left", pick(O("cup"), af=[("rightmost", 2)]),
  note="counting from the left, second to last = second from the right")

sec("test", "ordinal", "spoken")
I("the, uh, second block from your right", pick(O("block"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("block", 3)), out=["block_2"])
I("grab the third one from the left, the bottle", pick(O("bottle"), af=[("leftmost", 3)]),
  scene=S(*row("bottle", 4, dy=-0.15), cam=False), out=["bottle_3"])
I("so like the second closest cup to you", pick(O("cup"), af=[("frontmost", 2)], cue="robot"),
  scene=S(*col("cup", 3)), out=["cup_2"])
I("go for the fourth mug from my left", pick(O("mug"), af=[("leftmost", 4)], cue="user"),
  scene=S(*row("mug", 5, dy=-0.12)), out=["mug_2"], note="camera left = -y: mug_5, 4, 3, 2")

# --------------------------------------------------------------- superlatives, spoken / typed
sec("test", "superlative", "spoken")
I("the red one that's closest to you, grab that", pick(O("object", "red"), af=["frontmost"], cue="robot"),
  scene=S(o("apple_1", 0.3, 0.1, "green"), o("apple_2", 0.45, -0.1, "red"), o("block_1", 0.6, 0.2, "red")),
  out=["apple_2"])
I("uh get the apple that's farthest from you", pick(O("apple"), af=["backmost"], cue="robot"),
  scene=S(*col("apple", 3)), out=["apple_3"])
I("whichever cup is nearest to me", pick(O("cup"), af=["frontmost"], cue="user"),
  scene=S(*col("cup", 2), user=True), out=["cup_2"], note="no verb: a bare referring phrase is a pick")
I("the little bowl, the smallest one", pick(O("bowl", s="small"), af=["smallest"]))

sec("test", "superlative", "typed")
I("pick the green block nearest the yellow block", pick(O("block", "green"), closest(O("block", "yellow"))),
  scene=S(o("block_1", 0.4, 0.25, "green"), o("block_2", 0.4, -0.25, "green"), o("block_3", 0.4, 0.38, "blue"),
          o("block_4", 0.5, -0.35, "yellow")), out=["block_2"])
I("grab the biggest red ball", pick(O("ball", "red"), af=["largest"]),
  scene=S(o("ball_1", 0.4, 0.2, "red", size=(0.06, 0.06, 0.06)), o("ball_2", 0.4, 0.0, "red", size=(0.09, 0.09, 0.09)),
          o("ball_3", 0.4, -0.2, "blue", size=(0.12, 0.12, 0.12))), out=["ball_2"])
I("take the tallest glass", pick(O("glass"), af=["tallest"]),
  scene=S(o("glass_1", 0.45, 0.15, size=(0.07, 0.07, 0.16)), o("glass_2", 0.45, -0.15, size=(0.07, 0.07, 0.11))),
  out=["glass_1"])
I("get the banana furthest from the bowl", pick(O("banana"), farthest(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.3), o("banana_1", 0.5, 0.1), o("banana_2", 0.45, -0.3)), out=["banana_2"])
I("pick the third closest orange to the plate", pick(O("orange"), closest(O("plate"), rank=3)),
  scene=S(o("plate_1", 0.5, 0.35), o("orange_1", 0.5, 0.18), o("orange_2", 0.5, 0.04), o("orange_3", 0.5, -0.1),
          o("orange_4", 0.5, -0.25)), out=["orange_3"])
I("grab the leftmost yellow cup from the camera's view", pick(O("cup", "yellow"), af=["leftmost"], cue="camera"),
  scene=S(*row("cup", 3, colors=["yellow", "yellow", "blue"])), out=["cup_2"])

# --------------------------------------------------------------- middle, spoken
sec("test", "middle", "spoken")
I("the middle one. the mug", pick(O("mug"), af=["middle"]), scene=S(*row("mug", 3)), out=["mug_2"])
I("grab the, um, apple in the middle there", pick(O("apple"), af=["middle"]),
  scene=S(o("apple_1", 0.3, 0.0), o("apple_2", 0.5, 0.2), o("apple_3", 0.7, -0.2)), out=["defer"],
  note="x order 1,2,3 (middle 2); y order 3,1,2 (middle 1); equal spreads: axes disagree")
I("the middle red block, pick that up", pick(O("block", "red"), af=["middle"]),
  scene=S(*col("block", 5, dx=0.08, colors=["red", "blue", "red", "red", "green"])), out=["block_3"])

# --------------------------------------------------------------- negation / exclusion, typed
sec("test", "negation", "typed")
I("grab the cup thats not red", pick(O("cup", ex=[X("red")])),
  scene=S(o("cup_1", 0.45, 0.12, "red"), o("cup_2", 0.45, -0.12, "green")), out=["cup_2"])
I("not the blue bowl, the other 1", pick(O("bowl", ex=[O("bowl", "blue")])),
  scene=S(o("bowl_1", 0.45, 0.12, "blue"), o("bowl_2", 0.45, -0.12, "white")), out=["bowl_2"])
I("pick up the apple that isnt in the basket", pick(O("apple"), in_(O("basket"), neg=True)),
  scene=S(o("basket_1", 0.55, 0.2), o("apple_1", 0.55, 0.2, z=0.05), o("apple_2", 0.4, -0.15)), out=["apple_2"])
I("any plate except the red one", pick(O("plate", ex=[X("red")])),
  scene=S(o("plate_1", 0.45, 0.2, "red"), o("plate_2", 0.45, -0.05, "blue"), o("plate_3", 0.55, -0.3, "blue")),
  out=["defer"], note="two plates are not red")
I("grab the mug not next to the kettle", pick(O("mug"), nxt(O("kettle"), neg=True)),
  scene=S(o("kettle_1", 0.5, 0.25), o("mug_1", 0.5, 0.12), o("mug_2", 0.45, -0.25)), out=["mug_2"])
I("the block that is not green or red", pick(O("block", ex=[X("green"), X("red")])),
  scene=S(o("block_1", 0.4, 0.2, "green"), o("block_2", 0.4, 0.0, "red"), o("block_3", 0.4, -0.2, "blue")),
  out=["block_3"])

sec("test", "exclusion", "crowd")
I("take whatever fruit isn't the banana", pick(O("fruit", ex=[O("banana")])))
I("grab the cup, but not the one on the plate", pick(O("cup"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.2), o("cup_1", 0.5, 0.2, z=0.07), o("cup_2", 0.45, -0.15)), out=["cup_2"],
  note="'not the one on the plate' = a negated anchor")
I("pick a can other than the soda can", pick(O("can", ex=[O("soda can")])))

# --------------------------------------------------------------- other, benchmark voice
sec("test", "other", "benchmark-paraphrase")
I("put the black bowl on the plate and then the other black bowl on the stove",
  put(O("bowl", "black"), on(O("plate"))), put(O("bowl", "black", other=True), on(O("stove"))),
  scene=S(o("bowl_1", 0.4, 0.2, "black"), o("plate_1", 0.65, 0.25), o("stove_1", 0.65, -0.2)),
  out=["bowl_1", "plate_1", "defer"], note="only one black bowl: 'the other' has nothing left")
I("place a mug in the basket and the other mug on the tray",
  put(O("mug"), in_(O("basket"))), put(O("mug", other=True), on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.2), o("mug_2", 0.4, -0.2), o("basket_1", 0.65, 0.2), o("tray_1", 0.65, -0.2)),
  out=["defer"], note="'a mug' with two mugs: the program cannot say 'either'")
I("pick the white mug and place it on the plate, then put the other mug in the basket",
  put(O("mug", "white"), on(O("plate"))), put(O("mug", other=True), in_(O("basket"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.4, -0.2, "yellow and white"), o("plate_1", 0.65, 0.2),
          o("basket_1", 0.65, -0.25)), out=["mug_1", "plate_1", "mug_2", "basket_1"])

# --------------------------------------------------------------- coordination, three objects / crowd
sec("test", "coordination", "crowd")
I("put the apple, the pear and the lemon in the bowl",
  put(O("apple"), in_(O("bowl"))), put(O("pear"), in_(O("bowl"))), put(O("lemon"), in_(O("bowl"))),
  scene=S(o("apple_1", 0.35, 0.25), o("pear_1", 0.35, 0.05), o("lemon_1", 0.35, -0.15), o("bowl_1", 0.65, 0.0)),
  out=["apple_1", "bowl_1", "pear_1", "bowl_1", "lemon_1", "bowl_1"])
I("put the red block in the box and the blue block on the tray",
  put(O("block", "red"), in_(O("box"))), put(O("block", "blue"), on(O("tray"))),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, -0.2, "blue"), o("box_1", 0.65, 0.2, size=(0.2, 0.2, 0.1)),
          o("tray_1", 0.65, -0.2)), out=["block_1", "box_1", "block_2", "tray_1"])
I("move the spoon next to the bowl and the fork next to the plate",
  put(O("spoon"), nxt(O("bowl"))), put(O("fork"), nxt(O("plate"))))
I("put the cream cheese and the butter and the milk in the basket",
  put(O("cream cheese"), in_(O("basket"))), put(O("butter"), in_(O("basket"))), put(O("milk"), in_(O("basket"))))
I("put the yellow cup on the green plate and the green cup on the yellow plate",
  put(O("cup", "yellow"), on(O("plate", "green"))), put(O("cup", "green"), on(O("plate", "yellow"))),
  scene=S(o("cup_1", 0.35, 0.2, "yellow"), o("cup_2", 0.35, -0.2, "green"), o("plate_1", 0.65, 0.25, "yellow"),
          o("plate_2", 0.65, -0.25, "green")), out=["cup_1", "plate_2", "cup_2", "plate_1"])

sec("test", "coordination", "typed")
I("put the salad dressing n the bbq sauce in the basket", put(O("salad dressing"), in_(O("basket"))),
  put(O("bbq sauce"), in_(O("basket"))),
  scene=S(o("salad-dressing_1", 0.4, 0.2), o("bbq-sauce_1", 0.4, 0.0), o("ketchup_1", 0.35, -0.15),
          o("basket_1", 0.65, -0.2)), out=["salad-dressing_1", "basket_1", "bbq-sauce_1", "basket_1"])

# --------------------------------------------------------------- plurals, crowd
sec("test", "plural", "crowd")
I("grab both lemons and put them in the bowl", pick(O("lemon", n=2)), place(HELD, in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lemon_2", 0.4, 0.0), o("lime_1", 0.4, -0.2), o("bowl_1", 0.65, 0.0)),
  out=[["lemon_1", "lemon_2"], "bowl_1"] * 2)
I("put all of the blue blocks on the plate", pick(O("block", "blue", n="all")), place(HELD, on(O("plate"))),
  scene=S(o("block_1", 0.4, 0.2, "blue"), o("block_2", 0.4, 0.0, "red"), o("plate_1", 0.65, 0.0)),
  out=["block_1", "plate_1"], note="'all' with one member: a single pair")
I("put the three apples in the basket", pick(O("apple", n=3)), place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("basket_1", 0.65, 0.0)), out=["defer"],
  note="two apples for 'the three apples'")
I("stack both bowls on the plate", pick(O("bowl", n=2)), place(HELD, on(O("plate"))))
I("move all the cups to the tray", pick(O("cup", n="all")), place(HELD, on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.2), o("cup_2", 0.4, 0.0), o("cup_3", 0.4, -0.2), o("tray_1", 0.65, 0.0)),
  out=[["cup_1", "cup_2", "cup_3"], "tray_1"] * 3)

# --------------------------------------------------------------- ellipsis, spoken
sec("test", "ellipsis", "spoken")
I("ok the mug goes on the plate, and the pudding, uh, to the right of it", put(O("mug"), on(O("plate"))),
  pick(O("pudding")), place(HELD, right(DEST)),
  scene=S(o("mug_1", 0.4, 0.2), o("pudding_1", 0.4, -0.1), o("plate_1", 0.6, 0.0), cam=False),
  out=["mug_1", "plate_1", "pudding_1", "plate_1"])
I("put the apple in the basket and then the orange as well", put(O("apple"), in_(O("basket"))),
  pick(O("orange")), place(HELD, in_(DEST)),
  note="'as well' = the same destination (also a filler phrase)")
I("cup on the tray, then the saucer in front of it", put(O("cup"), on(O("tray"))), pick(O("saucer")),
  place(HELD, front(DEST)))

# --------------------------------------------------------------- regions, spoken
sec("test", "region", "spoken")
I("uh move the bowl to the centre of the table", put(O("bowl"), on(T("center"))))
I("the cup on the left side of the table, grab it", pick(O("cup"), on(T("left"))),
  scene=S(o("cup_1", 0.5, 0.3), o("cup_2", 0.5, -0.3)), out=["defer"], note="left side: frames disagree")
I("put the lemon in the back right corner", put(O("lemon"), on(T("back_right"))))
I("grab the mug from the middle of the table", pick(O("mug"), on(T("center"))),
  scene=S(o("mug_1", 0.5, 0.02), o("mug_2", 0.32, 0.33), o("mug_3", 0.68, -0.33)), out=["mug_1"])
I("put it in the corner of the table", place(HELD, on(O("table")), un=["corner"]),
  note="'corner' with no side at all: the table, and the word reported")

# --------------------------------------------------------------- parts, crowd
sec("test", "part", "crowd")
cab = [o("cabinet_1", 0.6, -0.25, material="wood", graspable=False),
       o("drawer_1", 0.6, -0.25, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
         receptacle=True),
       o("drawer_2", 0.6, -0.25, cat="drawer", part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
         receptacle=True)]
I("put the cup in the cabinet's top drawer", put(O("cup"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=S(o("cup_1", 0.4, 0.2), *cab), out=["cup_1", "drawer_1"])
I("drop the spoon into the bottom drawer", put(O("spoon"), in_(O("drawer", part="bottom drawer"))),
  scene=S(o("spoon_1", 0.4, 0.2), *cab), out=["spoon_1", "drawer_2"])
I("put the napkin in the middle drawer of the cabinet", put(O("napkin"), in_(O("drawer", part="middle drawer",
                                                                                   of=O("cabinet")))),
  scene=S(o("napkin_1", 0.4, 0.2), *cab), out=["napkin_1", "defer"], note="this cabinet has no middle drawer")
I("place the marker in the front compartment of the caddy",
  put(O("marker"), in_(O("compartment", part="front compartment", of=O("caddy")))))
I("pick the book out of the left compartment", pick(O("book"), in_(O("compartment", part="left compartment"))))
