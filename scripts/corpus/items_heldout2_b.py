"""Heldout2 split (session 4, untouched), part B: negation, exclusion, other, plurals,
coordination, ellipsis. Written from the schema and the README conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

# --------------------------------------------------------------- negation
sec(H, "negation", "asr")
I("take the cup not the green one", pick(O("cup", ex=[X("green")])),
  scene=S(o("cup_1", 0.45, 0.15, "green"), o("cup_2", 0.45, -0.15, "white")), out=["cup_2"],
  note="no punctuation; the negated colour excludes cup_1")
I("grab the mug that is not on the tray", pick(O("mug"), on(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.55, 0.15), o("mug_1", 0.55, 0.15, z=0.08), o("mug_2", 0.4, -0.2)), out=["mug_2"],
  note="mug_1 stands on the tray")
I("do not move the red mug", err=True, scene=S(o("mug_1", 0.5, 0.0, "red")), out=["defer"],
  note="a prohibition asks for no action")

sec(H, "negation", "elderly")
I("Not the blue tin, the other one, if you would", pick(O("tin", ex=[O("tin", "blue")])),
  scene=S(o("tin_1", 0.45, 0.15, "blue"), o("tin_2", 0.45, -0.15, "silver")), out=["tin_2"],
  note="'the other one' contrasts inside the same request: exclusion, no other flag")
I("Please don't touch the glass vase", err=True, scene=S(o("vase_1", 0.5, 0.0, material="glass")), out=["defer"],
  note="a prohibition: no primitives")

sec(H, "negation", "teen-chat")
I("the bowl thats not in the sink", pick(O("bowl"), in_(O("sink"), neg=True)),
  scene=S(o("sink_1", 0.6, 0.2, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False),
          o("bowl_1", 0.6, 0.2, z=0.05), o("bowl_2", 0.4, -0.2)), out=["bowl_2"], note="bowl_1 sits in the sink")
I("get the block that isnt red", pick(O("block", ex=[X("red")])),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.45, 0.0, "blue"), o("block_3", 0.5, -0.2, "red")),
  out=["block_2"], note="'isnt' = isn't; one non-red block")

sec(H, "negation", "warehouse")
I("grab the box that isn't on the pallet", pick(O("box"), on(O("pallet"), neg=True)),
  scene=S(o("pallet_1", 0.6, 0.15, size=(0.3, 0.3, 0.03), receptacle=True), o("box_1", 0.6, 0.15, z=0.11),
          o("box_2", 0.4, -0.2)), out=["box_2"], note="box_1 rests on the pallet")
I("grab the box that isn't on the pallet", pick(O("box"), on(O("pallet"), neg=True)),
  scene=S(o("pallet_1", 0.6, 0.15, size=(0.3, 0.3, 0.03), receptacle=True), o("box_1", 0.6, 0.15, z=0.11),
          o("box_2", 0.4, -0.2), o("box_3", 0.45, -0.05)), out=["defer"], note="two boxes are off the pallet")
I("take the tote that's not blue", pick(O("tote", ex=[X("blue")])),
  scene=S(o("tote_1", 0.4, 0.2, "blue"), o("tote_2", 0.4, 0.0, "gray"), o("tote_3", 0.6, -0.2, "gray")),
  out=["defer"], note="two grey totes remain")

sec(H, "negation", "second-language")
I("Take the bottle, not green.", pick(O("bottle", ex=[X("green")])),
  scene=S(o("bottle_1", 0.45, 0.15, "green"), o("bottle_2", 0.45, -0.15, "brown")), out=["bottle_2"],
  note="the bare negated colour is an exclusion on the bottle")
I("Give me apple which is not in bowl.", pick(O("apple"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.55, 0.2), o("apple_1", 0.55, 0.2, z=0.06), o("apple_2", 0.4, -0.15)), out=["apple_2"],
  note="article drops; apple_1 is inside the bowl")

sec(H, "negation", "lab-tech")
I("grab the flask that's not on the hot plate", pick(O("flask"), on(O("hot plate"), neg=True)),
  scene=S(o("hot-plate_1", 0.55, 0.2, size=(0.2, 0.2, 0.06), receptacle=True, graspable=False),
          o("flask_1", 0.55, 0.2, z=0.1), o("flask_2", 0.4, -0.15), o("plate_1", 0.6, -0.25)),
  out=["flask_2"], note="'hot plate' is the landmark (a plain plate is there too); flask_1 is on it")

sec(H, "negation", "kitchen")
I("hand me the knife that isn't on the cutting board", pick(O("knife"), on(O("cutting board"), neg=True)),
  scene=S(o("cutting-board_1", 0.55, 0.1, size=(0.3, 0.2, 0.02), receptacle=True), o("knife_1", 0.55, 0.1, z=0.03),
          o("knife_2", 0.4, -0.2)), out=["knife_2"], note="knife_1 lies on the board")

sec(H, "negation", "crowd")
I("pick the spoon that is not next to the bowl", pick(O("spoon"), nxt(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2), o("spoon_1", 0.5, 0.06), o("spoon_2", 0.45, -0.3)), out=["spoon_2"],
  note="spoon_1 lies beside the bowl")
I("the cup missing its lid", pick(O("cup"), un=["missing its lid"]),
  note="a missing part has no slot")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", "asr")
I("grab any fruit except the banana", pick(O("fruit", ex=[O("banana")])))
I("everything except the plate goes in the bin", pick(O("object", ex=[O("plate")], n="all")),
  place(HELD, in_(O("bin"))), note="'goes in' = put in; 'everything' = all objects")

sec(H, "exclusion", "elderly")
I("Anything but the scissors, please", pick(O("object", ex=[O("scissors")])),
  scene=S(o("scissors_1", 0.45, 0.15), o("tape_1", 0.45, -0.15)), out=["tape_1"],
  note="one graspable object other than the scissors")

sec(H, "exclusion", "teen-chat")
I("any mug except the white 1", pick(O("mug", ex=[X("white")])),
  scene=S(o("mug_1", 0.45, 0.15, "white"), o("mug_2", 0.45, -0.15, "black")), out=["mug_2"], note="'1' = one")

sec(H, "exclusion", "warehouse")
I("move every tote except the red one onto the pallet", pick(O("tote", ex=[X("red")], n="all")),
  place(HELD, on(O("pallet"))),
  scene=S(o("tote_1", 0.4, 0.25, "red"), o("tote_2", 0.4, 0.05, "blue"), o("tote_3", 0.4, -0.15, "gray"),
          o("pallet_1", 0.7, -0.1, size=(0.3, 0.3, 0.03), receptacle=True)),
  out=[["tote_2", "tote_3"], "pallet_1", ["tote_2", "tote_3"], "pallet_1"],
  note="'every' = all; the red tote is excluded, the other two go one by one")

sec(H, "exclusion", "second-language")
I("All cups besides the blue, put in the sink.", pick(O("cup", ex=[X("blue")], n="all")), place(HELD, in_(O("sink"))),
  scene=S(o("cup_1", 0.4, 0.2, "blue"), o("cup_2", 0.4, 0.0, "red"), o("cup_3", 0.45, -0.15, "white"),
          o("sink_1", 0.7, 0.0, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=[["cup_2", "cup_3"], "sink_1", ["cup_2", "cup_3"], "sink_1"], note="fronted object; 'besides the blue' = except")

sec(H, "exclusion", "lab-tech")
I("grab any screwdriver other than the phillips", pick(O("screwdriver", ex=[O("phillips screwdriver")])),
  note="'the phillips' = the phillips screwdriver")

sec(H, "exclusion", "kitchen")
I("any pot but the big one", pick(O("pot", ex=[X(s="large")])),
  scene=S(o("pot_1", 0.45, 0.2, size_attr="large"), o("pot_2", 0.45, -0.15, size_attr="small")), out=["pot_2"],
  note="'big' -> large")

sec(H, "exclusion", "crowd")
I("pick a block other than the yellow ones", pick(O("block", ex=[X("yellow")])),
  scene=S(o("block_1", 0.4, 0.2, "yellow"), o("block_2", 0.45, 0.0, "yellow"), o("block_3", 0.5, -0.2, "green")),
  out=["block_3"], note="one block is not yellow")
I("grab whichever cup isn't purple or pink", pick(O("cup", ex=[X("purple"), X("pink")])),
  scene=S(o("cup_1", 0.4, 0.2, "purple"), o("cup_2", 0.45, 0.0, "pink"), o("cup_3", 0.5, -0.2, "teal")),
  out=["cup_3"], note="two excluded colours")

# --------------------------------------------------------------- other
sec(H, "other", "asr")
I("put the red mug on the tray and the other mug in the sink",
  put(O("mug", "red"), on(O("tray"))), put(O("mug", other=True), in_(O("sink"))),
  scene=S(o("mug_1", 0.4, 0.2, "red"), o("mug_2", 0.4, -0.15, "white"), o("tray_1", 0.65, 0.2),
          o("sink_1", 0.65, -0.25, size=(0.3, 0.25, 0.12), receptacle=True, graspable=False)),
  out=["mug_1", "tray_1", "mug_2", "sink_1"], note="'the other mug' = not the one just moved")

sec(H, "other", "warehouse")
I("move one box to the pallet then the other box to the shelf",
  put(O("box"), on(O("pallet"))), put(O("box", other=True), on(O("shelf"))),
  scene=S(o("box_1", 0.4, 0.2), o("box_2", 0.4, -0.1), o("pallet_1", 0.7, 0.2, size=(0.3, 0.3, 0.03), receptacle=True),
          o("shelf_1", 0.7, -0.25, size=(0.3, 0.2, 0.1), receptacle=True, graspable=False)),
  out=["defer"], note="'one box' = either: the program cannot say 'any', so the first pick clarifies")

sec(H, "other", "elderly")
I("Put the blue cup on the saucer, and the other cup next to the kettle",
  put(O("cup", "blue"), on(O("saucer"))), put(O("cup", other=True), nxt(O("kettle"))),
  scene=S(o("cup_1", 0.4, 0.2, "blue"), o("cup_2", 0.4, -0.1, "white"), o("saucer_1", 0.6, 0.2, size=(0.14, 0.14, 0.02), receptacle=True),
          o("kettle_1", 0.65, -0.2)), out=["cup_1", "saucer_1", "cup_2", "kettle_1"],
  note="'the other cup' = the one not moved first")

sec(H, "other", "kitchen")
I("put one egg in the bowl and the other egg in the pan",
  put(O("egg"), in_(O("bowl"))), put(O("egg", other=True), in_(O("pan"))),
  scene=S(o("egg_1", 0.4, 0.1), o("egg_2", 0.4, -0.1), o("bowl_1", 0.65, 0.2), o("pan_1", 0.65, -0.2)),
  out=["defer"], note="'one egg' does not say which")

sec(H, "other", "benchmark-paraphrase-2")
I("lift the blue cube and set it on the other cube", pick(O("cube", "blue")), place(HELD, on(O("cube", other=True))),
  scene=S(o("cube_1", 0.45, 0.15, "blue"), o("cube_2", 0.5, -0.15, "yellow")), out=["cube_1", "cube_2"],
  note="the other cube = not the one just picked (ManiSkill-style stacking)")

sec(H, "other", "second-language")
I("The green apple take, then the other apple take.", pick(O("apple", "green")), pick(O("apple", other=True)),
  note="object-verb order; two picks")

# --------------------------------------------------------------- plurals
sec(H, "plural", "asr")
I("put both of the apples in the bowl", pick(O("apple", n=2)), place(HELD, in_(O("bowl"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("bowl_1", 0.65, -0.2)),
  out=[["apple_1", "apple_2"], "bowl_1", ["apple_1", "apple_2"], "bowl_1"], note="exactly two apples")
I("put the too blocks on the tray", pick(O("block", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("block_1", 0.4, 0.2), o("block_2", 0.4, 0.0), o("block_3", 0.4, -0.2), o("tray_1", 0.65, 0.0)),
  out=["defer"], note="ASR homophone 'too' = two; three blocks for 'the two blocks'")

sec(H, "plural", "warehouse")
I("put all the boxes on the pallet", pick(O("box", n="all")), place(HELD, on(O("pallet"))),
  scene=S(o("box_1", 0.4, 0.2), o("box_2", 0.4, -0.05), o("tote_1", 0.5, 0.3),
          o("pallet_1", 0.7, -0.2, size=(0.3, 0.3, 0.03), receptacle=True)),
  out=[["box_1", "box_2"], "pallet_1", ["box_1", "box_2"], "pallet_1"], note="the tote is not a box")
I("stack both totes on the cart", pick(O("tote", n=2)), place(HELD, on(O("cart"))),
  scene=S(o("tote_1", 0.4, 0.2), o("tote_2", 0.4, -0.05), o("cart_1", 0.7, -0.2, size=(0.3, 0.2, 0.05), receptacle=True)),
  out=[["tote_1", "tote_2"], "cart_1", ["tote_1", "tote_2"], "cart_1"], note="'stack ... on' = put on")

sec(H, "plural", "teen-chat")
I("put all 3 cans in the bin", pick(O("can", n=3)), place(HELD, in_(O("bin"))),
  scene=S(o("can_1", 0.4, 0.25), o("can_2", 0.4, 0.05), o("can_3", 0.4, -0.15), o("bin_1", 0.7, -0.2, size=(0.3, 0.25, 0.2))),
  out=[["can_1", "can_2", "can_3"], "bin_1", ["can_1", "can_2", "can_3"], "bin_1", ["can_1", "can_2", "can_3"], "bin_1"],
  note="'all 3' = count 3, three cans")
I("put all 3 cans in the bin", pick(O("can", n=3)), place(HELD, in_(O("bin"))),
  scene=S(o("can_1", 0.4, 0.25), o("can_2", 0.4, 0.05), o("can_3", 0.4, -0.15), o("can_4", 0.55, 0.2),
          o("bin_1", 0.7, -0.2, size=(0.3, 0.25, 0.2))), out=["defer"], note="four cans for 'all 3'")

sec(H, "plural", "elderly")
I("Would you put the two teacups in the sink for me", pick(O("teacup", n=2)), place(HELD, in_(O("sink"))),
  scene=S(o("teacup_1", 0.4, 0.2), o("teacup_2", 0.45, 0.0), o("sink_1", 0.65, -0.2, size=(0.3, 0.25, 0.12),
          receptacle=True, graspable=False)),
  out=[["teacup_1", "teacup_2"], "sink_1", ["teacup_1", "teacup_2"], "sink_1"], note="exactly two teacups")

sec(H, "plural", "second-language")
I("Put all red blocks in box.", pick(O("block", "red", n="all")), place(HELD, in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.45, 0.0, "red"), o("block_3", 0.4, -0.15, "blue"),
          o("box_1", 0.7, -0.2, size=(0.2, 0.2, 0.1))),
  out=[["block_1", "block_2"], "box_1", ["block_1", "block_2"], "box_1"], note="article drops; the blue block stays")

sec(H, "plural", "lab-tech")
I("move both beakers to the tray", pick(O("beaker", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("beaker_1", 0.4, 0.2), o("beaker_2", 0.45, 0.0), o("flask_1", 0.4, -0.15), o("tray_1", 0.68, -0.2)),
  out=[["beaker_1", "beaker_2"], "tray_1", ["beaker_1", "beaker_2"], "tray_1"], note="a tray is a support: 'to' = on")

sec(H, "plural", "kitchen")
I("put the carrots in the pot", pick(O("carrot", n="all")), place(HELD, in_(O("pot"))),
  scene=S(o("carrot_1", 0.4, 0.2), o("carrot_2", 0.4, 0.0), o("potato_1", 0.4, -0.15), o("pot_1", 0.68, -0.2)),
  out=[["carrot_1", "carrot_2"], "pot_1", ["carrot_1", "carrot_2"], "pot_1"], note="a bare plural = all of them")
I("put all three onions on the cutting board", pick(O("onion", n=3)), place(HELD, on(O("cutting board"))),
  scene=S(o("onion_1", 0.4, 0.2), o("onion_2", 0.4, 0.0), o("cutting-board_1", 0.68, -0.2, size=(0.3, 0.2, 0.02),
          receptacle=True)), out=["defer"], note="only two onions for 'all three'")

sec(H, "plural", "crowd")
I("put the green blocks in the bowl", pick(O("block", "green", n="all")), place(HELD, in_(O("bowl"))),
  scene=S(o("block_1", 0.4, 0.2, "green"), o("block_2", 0.45, 0.0, "green"), o("block_3", 0.4, -0.15, "blue"),
          o("bowl_1", 0.7, -0.2)), out=[["block_1", "block_2"], "bowl_1", ["block_1", "block_2"], "bowl_1"],
  note="bare plural with a colour: both green blocks")
I("the two small bowls, put them on the shelf", pick(O("bowl", s="small", n=2)), place(HELD, on(O("shelf"))),
  note="'them' = the plural referent")

# --------------------------------------------------------------- coordination
sec(H, "coordination", "asr")
I("put the fork and the knife in the drawer", put(O("fork"), in_(O("drawer"))), put(O("knife"), in_(O("drawer"))),
  scene=S(o("fork_1", 0.4, 0.2), o("knife_1", 0.4, 0.05), o("spoon_1", 0.4, -0.1),
          o("drawer_1", 0.7, -0.2, receptacle=True, graspable=False)),
  out=["fork_1", "drawer_1", "knife_1", "drawer_1"], note="two pick/place pairs; the spoon stays")
I("grab the salt shaker and put it next to the pepper shaker and then put the sponge in the sink",
  put(O("salt shaker"), nxt(O("pepper shaker"))), put(O("sponge"), in_(O("sink"))),
  scene=S(o("salt-shaker_1", 0.4, 0.2), o("pepper-shaker_1", 0.55, 0.3), o("sponge_1", 0.4, -0.1),
          o("sink_1", 0.68, -0.25, size=(0.3, 0.25, 0.12), receptacle=True, graspable=False)),
  out=["salt-shaker_1", "pepper-shaker_1", "sponge_1", "sink_1"], note="a run-on of two requests")

sec(H, "coordination", "elderly")
I("Put the glasses case and the remote on the side table", put(O("glasses case"), on(O("side table"))),
  put(O("remote"), on(O("side table"))),
  scene=S(o("glasses-case_1", 0.4, 0.2), o("remote_1", 0.4, 0.0), o("phone_1", 0.4, -0.15),
          o("side-table_1", 0.7, -0.25, size=(0.3, 0.3, 0.05), receptacle=True, graspable=False)),
  out=["glasses-case_1", "side-table_1", "remote_1", "side-table_1"], note="free-text categories")

sec(H, "coordination", "teen-chat")
I("put the red cup on the plate n the blue cup in the bowl", put(O("cup", "red"), on(O("plate"))),
  put(O("cup", "blue"), in_(O("bowl"))),
  scene=S(o("cup_1", 0.4, 0.2, "red"), o("cup_2", 0.4, -0.05, "blue"), o("plate_1", 0.68, 0.2), o("bowl_1", 0.68, -0.2)),
  out=["cup_1", "plate_1", "cup_2", "bowl_1"], note="'n' = and")

sec(H, "coordination", "warehouse")
I("put the small box on the shelf and the big box on the pallet", put(O("box", s="small"), on(O("shelf"))),
  put(O("box", s="large"), on(O("pallet"))),
  scene=S(o("box_1", 0.4, 0.2, size_attr="small"), o("box_2", 0.4, -0.05, size_attr="large", size=(0.2, 0.15, 0.2)),
          o("shelf_1", 0.7, 0.25, size=(0.3, 0.2, 0.1), receptacle=True, graspable=False),
          o("pallet_1", 0.7, -0.2, size=(0.3, 0.3, 0.03), receptacle=True)),
  out=["box_1", "shelf_1", "box_2", "pallet_1"], note="'big' -> large")

sec(H, "coordination", "second-language")
I("Apple put in bowl, banana put on plate.", put(O("apple"), in_(O("bowl"))), put(O("banana"), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.2), o("banana_1", 0.4, -0.05), o("bowl_1", 0.68, 0.2), o("plate_1", 0.68, -0.2)),
  out=["apple_1", "bowl_1", "banana_1", "plate_1"], note="object-verb order, no articles")

sec(H, "coordination", "lab-tech")
I("put the beaker on the hot plate and the thermometer in the beaker", put(O("beaker"), on(O("hot plate"))),
  put(O("thermometer"), in_(O("beaker"))),
  scene=S(o("beaker_1", 0.4, 0.2, receptacle=True), o("thermometer_1", 0.4, -0.1, size=(0.15, 0.02, 0.02)),
          o("hot-plate_1", 0.68, 0.0, size=(0.2, 0.2, 0.06), receptacle=True, graspable=False)),
  out=["beaker_1", "hot-plate_1", "thermometer_1", "beaker_1"], note="the second destination is the beaker just moved")

sec(H, "coordination", "kitchen")
I("put the whisk and the spatula in the utensil holder", put(O("whisk"), in_(O("utensil holder"))),
  put(O("spatula"), in_(O("utensil holder"))))
I("put the garlic on the cutting board and the onion too", put(O("garlic"), on(O("cutting board"))),
  pick(O("onion")), place(HELD, on(DEST)),
  scene=S(o("garlic_1", 0.4, 0.2), o("onion_1", 0.4, -0.05), o("cutting-board_1", 0.68, -0.1, size=(0.3, 0.2, 0.02),
          receptacle=True)), out=["garlic_1", "cutting-board_1", "onion_1", "cutting-board_1"],
  cls="ellipsis", note="'too' = the same destination")

sec(H, "coordination", "crowd")
I("put both the lemon and the lime in the bowl", put(O("lemon"), in_(O("bowl"))), put(O("lime"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lime_1", 0.4, 0.0), o("orange_1", 0.4, -0.2, "orange"), o("bowl_1", 0.68, -0.1)),
  out=["lemon_1", "bowl_1", "lime_1", "bowl_1"], note="'both the X and the Y' is coordination, no count")
I("the yellow block goes on the red one and the blue block on the yellow one",
  put(O("block", "yellow"), on(O("block", "red"))), put(O("block", "blue"), on(O("block", "yellow"))),
  scene=S(o("block_1", 0.4, 0.2, "yellow"), o("block_2", 0.55, -0.1, "red"), o("block_3", 0.4, -0.25, "blue"),
          cam=False), out=["block_1", "block_2", "block_3", "block_1"],
  note="'the red one' = the red block; the yellow block is the second destination")

# --------------------------------------------------------------- ellipsis
sec(H, "ellipsis", "asr")
I("put the cup on the tray and the spoon too", put(O("cup"), on(O("tray"))), pick(O("spoon")), place(HELD, on(DEST)),
  scene=S(o("cup_1", 0.4, 0.2), o("spoon_1", 0.4, -0.05), o("tray_1", 0.68, 0.0), o("plate_1", 0.68, -0.3)),
  out=["cup_1", "tray_1", "spoon_1", "tray_1"], note="'too' = the previous destination")
I("put the mug on the plate and the napkin to its left", put(O("mug"), on(O("plate"))), pick(O("napkin")),
  place(HELD, left(DEST)),
  scene=S(o("mug_1", 0.4, 0.2), o("napkin_1", 0.4, -0.1), o("plate_1", 0.65, 0.0), cam=False),
  out=["mug_1", "plate_1", "napkin_1", "plate_1"], note="'its left' = left of the previous destination; robot frame only")

sec(H, "ellipsis", "teen-chat")
I("put the banana in the bowl n the orange as well", put(O("banana"), in_(O("bowl"))), pick(O("orange")),
  place(HELD, in_(DEST)),
  scene=S(o("banana_1", 0.4, 0.2), o("orange_1", 0.4, -0.05, "orange"), o("bowl_1", 0.68, 0.0), o("bowl_2", 0.68, -0.3)),
  out=["banana_1", "defer"], note="two bowls: the first destination is already ambiguous")

sec(H, "ellipsis", "warehouse")
I("put the red tote on the cart and the blue one next to it", put(O("tote", "red"), on(O("cart"))),
  pick(O("tote", "blue")), place(HELD, nxt(DEST)),
  scene=S(o("tote_1", 0.4, 0.2, "red"), o("tote_2", 0.4, -0.05, "blue"), o("cart_1", 0.7, 0.0, size=(0.3, 0.2, 0.05),
          receptacle=True)), out=["tote_1", "cart_1", "tote_2", "cart_1"],
  note="'the blue one' = the blue tote; 'next to it' after a place = the previous destination")

sec(H, "ellipsis", "elderly")
I("Put the sugar bowl on the tray, and the milk jug as well", put(O("sugar bowl"), on(O("tray"))),
  pick(O("milk jug")), place(HELD, on(DEST)),
  scene=S(o("sugar-bowl_1", 0.4, 0.2), o("milk-jug_1", 0.4, -0.05), o("bowl_1", 0.5, 0.35), o("tray_1", 0.68, -0.15)),
  out=["sugar-bowl_1", "tray_1", "milk-jug_1", "tray_1"], note="'sugar bowl' is not the plain bowl")

sec(H, "ellipsis", "second-language")
I("Put cup on plate and also the spoon.", put(O("cup"), on(O("plate"))), pick(O("spoon")), place(HELD, on(DEST)),
  scene=S(o("cup_1", 0.4, 0.2), o("spoon_1", 0.4, -0.05), o("plate_1", 0.68, 0.0)),
  out=["cup_1", "plate_1", "spoon_1", "plate_1"], note="'and also the spoon' = the spoon to the same destination")

sec(H, "ellipsis", "kitchen")
I("put the lid on the pot and the ladle beside it", put(O("lid"), on(O("pot"))), pick(O("ladle")), place(HELD, nxt(DEST)),
  scene=S(o("lid_1", 0.4, 0.2), o("ladle_1", 0.4, -0.05), o("pot_1", 0.68, 0.0)),
  out=["lid_1", "pot_1", "ladle_1", "pot_1"], note="'beside it' right after a place = next to the previous destination")

sec(H, "ellipsis", "lab-tech")
I("put the pipette in the rack and the test tube as well", put(O("pipette"), in_(O("rack"))), pick(O("test tube")),
  place(HELD, in_(DEST)))
I("set the flask on the tray and then the beaker to the right of it", put(O("flask"), on(O("tray"))),
  pick(O("beaker")), place(HELD, right(DEST)),
  scene=S(o("flask_1", 0.4, 0.2), o("beaker_1", 0.4, -0.05), o("tray_1", 0.68, 0.0)),
  out=["flask_1", "tray_1", "beaker_1", "defer"], note="right of the tray: robot and camera right disagree")
