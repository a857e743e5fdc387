"""heldout10, part E (author F17, ids 101-199): ``benchmark-paraphrase-9``: task language in the
style of manipulation benchmarks (LIBERO, CALVIN, RLBench, VIMA, Language-Table, BEHAVIOR,
RoboCasa, Open-X) and human paraphrases of it, reworded by hand. Conventions: the docstring of
items_heldout10_d.py."""

from build import I, sec
from kit import *
from items_heldout10_d import R, table

H = "heldout10"
B = "benchmark-paraphrase-9"

# ----------------------------------------------------------------------------- plain
sec(H, "plain", B, first=101)
I("Task: place the alphabet soup into the basket.",
  put(O("alphabet soup"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.25), o("tomato-sauce_1", 0.4, 0.05), R("basket_1", 0.6, -0.25), cam=False),
  out=["alphabet-soup_1", "basket_1"], note="label consumed; one alphabet soup, the basket holds it")
I("pick the cream cheese box up and set it on the wooden tray",
  put(O("cream cheese box"), on(O("tray", m="wood"))),
  scene=S(o("cream-cheese-box_1", 0.4, 0.25), o("butter_1", 0.4, 0.05), R("tray_1", 0.6, -0.2, material="wood"),
          R("tray_2", 0.3, -0.2, material="plastic"), cam=False),
  out=["cream-cheese-box_1", "tray_1"], note="the wooden tray is tray_1; the plastic one does not fit the material")
I("[calvin] lift the blue block",
  pick(O("block", "blue")),
  scene=S(o("block_1", 0.5, 0.2, "blue"), o("block_2", 0.5, -0.2, "red"), cam=False), out=["block_1"],
  note="episode label is formatting; 'lift X' alone is a pick")
I("Please relocate the butter to the plate.",
  put(O("butter"), on(O("plate"))),
  scene=S(o("butter_1", 0.4, 0.25), o("cream-cheese_1", 0.4, 0.0), R("plate_1", 0.6, -0.25), cam=False),
  out=["butter_1", "plate_1"], note="relocate = put; 'to' a support = on")
I("Task 3: move the moka pot onto the stove",
  put(O("moka pot"), on(O("stove"))),
  scene=S(o("moka-pot_1", 0.35, 0.3), R("stove_1", 0.6, -0.15)), out=["moka-pot_1", "stove_1"],
  note="move X onto Y = put on; no direction word, so the camera does not matter")
I("Episode 7 -- put the chocolate pudding in the bowl",
  put(O("chocolate pudding"), in_(O("bowl"))),
  scene=S(o("chocolate-pudding_1", 0.4, 0.25), o("milk_1", 0.4, 0.05), R("bowl_1", 0.6, -0.25), cam=False),
  out=["chocolate-pudding_1", "bowl_1"], note="episode label consumed; one pudding, one bowl")
I("could you take the ketchup out of the basket and put it on the plate",
  put(O("ketchup"), on(O("plate")), in_(O("basket"))),
  scene=S(R("basket_1", 0.6, 0.2), o("ketchup_1", 0.6, 0.2, z=0.1), o("ketchup_2", 0.4, -0.05), R("plate_1", 0.6, -0.3),
          cam=False), out=["ketchup_1", "plate_1"],
  note="a source 'out of' a container = in anchor on the pick; ketchup_1 is in the basket, ketchup_2 on the table")

# ----------------------------------------------------------------------------- multiword
sec(H, "multiword", B, first=101)
I("pick up the salad dressing bottle and put it in the basket",
  put(O("salad dressing bottle"), in_(O("basket"))),
  scene=S(o("salad-dressing-bottle_1", 0.4, 0.3, size=(0.06, 0.06, 0.2)), o("bbq-sauce_1", 0.4, 0.1),
          R("basket_1", 0.6, -0.25), cam=False), out=["salad-dressing-bottle_1", "basket_1"],
  note="multi-word name as said")
I("put the orange juice carton in the wire basket",
  put(O("orange juice carton"), in_(O("wire basket"))),
  scene=S(o("orange-juice-carton_1", 0.4, 0.3, size=(0.07, 0.07, 0.2)), o("milk_1", 0.4, 0.1),
          R("wire-basket_1", 0.6, -0.25, size=(0.3, 0.22, 0.12)), R("basket_1", 0.25, -0.3, "brown", material="wicker"),
          cam=False), out=["orange-juice-carton_1", "wire-basket_1"],
  note="'wire basket' is a name (wire is no material word of the lexicon); the wicker basket is a different name")
I("place the soda_can inside the recycling_bin",
  put(O("soda can"), in_(O("recycling bin"))),
  scene=S(o("soda-can_1", 0.4, 0.3, "red"), R("recycling-bin_1", 0.6, -0.25, "blue", size=(0.25, 0.25, 0.3)),
          R("bin_1", 0.25, -0.3, "gray", size=(0.2, 0.2, 0.25)), cam=False), out=["soda-can_1", "recycling-bin_1"],
  note="underscore names read as their words")
I("move the SaltShaker to the left of the PepperShaker",
  put(O("salt shaker"), left(O("pepper shaker"))),
  scene=S(o("salt-shaker_1", 0.35, -0.3), R("pepper-shaker_1", 0.6, 0.0), cam=False),
  out=["salt-shaker_1", "pepper-shaker_1"], note="CamelCase read as words; move X to the left of Y = put, placeable")
I("put the cutting board onto the dish rack",
  put(O("cutting board"), on(O("dish rack"))),
  scene=S(o("cutting-board_1", 0.35, 0.2, size=(0.3, 0.2, 0.02)), R("dish-rack_1", 0.65, -0.2, size=(0.4, 0.3, 0.12))),
  out=["cutting-board_1", "dish-rack_1"],
  note="multi-word names as said; the 30x20 board fits the 40x30 rack")

# ----------------------------------------------------------------------------- region
sec(H, "region", B, first=101)
I("put the green cube in the front right area of the table",
  put(O("cube", "green"), on(T("front_right"))),
  scene=S(table(), o("cube_1", 0.6, 0.3, "green"), o("cube_2", 0.6, 0.0, "red"), cam=False),
  out=["cube_1", "table_1"], note="a table region as a destination takes on; robot frame only")
I("place the lemon at the centre of the table",
  put(O("lemon"), on(T("center"))),
  scene=S(table(), o("lemon_1", 0.3, 0.35), o("lime_1", 0.3, -0.35)), out=["lemon_1", "table_1"],
  note="center is frame-free, so the camera does not matter")
I("slide the yellow hexagon to the left side of the table",
  put(O("hexagon", "yellow"), on(T("left"))),
  scene=S(table(), o("hexagon_1", 0.5, -0.3, "yellow", size=(0.06, 0.06, 0.02)),
          o("hexagon_2", 0.5, -0.1, "red", size=(0.06, 0.06, 0.02)), cam=False), out=["hexagon_1", "table_1"],
  note="slide = put on; left side of the table in the robot frame")
I("move the block on the back of the table to the front of the table",
  put(O("block"), on(T("front")), on(T("back"))),
  scene=S(table(), o("block_1", 0.85, 0.0, "blue"), o("block_2", 0.2, 0.3, "blue")), out=["defer"],
  note="the camera is in view and its front is the robot's back: the frames disagree on which block is at the back, defer")

# ----------------------------------------------------------------------------- part
sec(H, "part", B, first=101)
I("put the black bowl in the top drawer of the cabinet",
  put(O("bowl", "black"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=S(o("bowl_1", 0.35, -0.25, "black"), o("bowl_2", 0.35, -0.05, "white"),
          o("cabinet_1", 0.65, 0.3, size=(0.3, 0.3, 0.4)),
          R("drawer_1", 0.65, 0.3, size=(0.28, 0.28, 0.1), z=0.33, part_of="cabinet_1", part="top drawer"),
          R("drawer_2", 0.65, 0.3, size=(0.28, 0.28, 0.1), z=0.12, part_of="cabinet_1", part="bottom drawer"),
          cam=False), out=["bowl_1", "drawer_1"], note="the black bowl into the cabinet's top drawer (13 cm bowl, 28 cm drawer)")
I("place the spatula into the left compartment of the utensil caddy",
  put(O("spatula"), in_(O("compartment", part="left compartment", of=O("utensil caddy")))),
  scene=S(o("spatula_1", 0.35, -0.25, size=(0.25, 0.06, 0.02)),
          o("utensil-caddy_1", 0.6, 0.2, size=(0.16, 0.3, 0.1)),
          R("compartment_1", 0.6, 0.275, size=(0.14, 0.14, 0.08), part_of="utensil-caddy_1", part="left compartment"),
          R("compartment_2", 0.6, 0.125, size=(0.14, 0.14, 0.08), part_of="utensil-caddy_1", part="right compartment"),
          cam=False), out=["spatula_1", "compartment_1"],
  note="'left compartment' is a part name, not a frame word; the spatula's narrow side (6 cm) fits 14 cm")
I("put the mug on the back burner",
  put(O("mug"), on(O("burner", part="back burner"))),
  scene=S(o("mug_1", 0.3, -0.3, "white"), o("stove_1", 0.6, 0.15, size=(0.4, 0.4, 0.05)),
          R("burner_1", 0.7, 0.15, size=(0.15, 0.15, 0.01), z=0.055, part_of="stove_1", part="back burner"),
          R("burner_2", 0.5, 0.15, size=(0.15, 0.15, 0.01), z=0.055, part_of="stove_1", part="front burner")),
  out=["mug_1", "burner_1"], note="a part named without its parent; only burner_1 declares 'back burner'")
I("take the pot off the left burner of the stove",
  pick(O("pot"), on(O("burner", part="left burner", of=O("stove")))),
  scene=S(o("stove_1", 0.6, 0.15, size=(0.45, 0.4, 0.05)),
          o("burner_1", 0.6, 0.05, size=(0.18, 0.18, 0.01), z=0.055, part_of="stove_1", part="right burner"),
          o("pot_1", 0.6, 0.05, z=0.12), o("pot_2", 0.3, -0.3)),
  out=["defer"], note="the stove declares no left burner: the pick aborts on the missing part, never the pot on the right burner")

# ----------------------------------------------------------------------------- verb
sec(H, "verb", B, first=101)
I("stack the green cube on top of the yellow cube",
  put(O("cube", "green"), on(O("cube", "yellow"))),
  scene=S(o("cube_1", 0.4, 0.25, "green"), R("cube_2", 0.4, -0.05, "yellow"), o("cube_3", 0.6, 0.1, "red"), cam=False),
  out=["cube_1", "cube_2"], note="stack X on Y = put on; the yellow cube is the support")
I("transfer the tomato to the bowl",
  put(O("tomato"), in_(O("bowl"))),
  scene=S(o("tomato_1", 0.4, 0.25, "red"), o("potato_1", 0.4, 0.0), R("bowl_1", 0.6, -0.25), cam=False),
  out=["tomato_1", "bowl_1"], note="transfer = put; 'to' a container = in")
I("drop the carrot into the soup pot",
  put(O("carrot"), in_(O("soup pot"))),
  scene=S(o("carrot_1", 0.35, 0.25), o("carrot_2", 0.35, 0.0), R("soup-pot_1", 0.6, -0.25, size=(0.22, 0.22, 0.14)),
          cam=False), out=["defer"],
  note="two identical carrots: the pick is ambiguous, defer")
I("set the wine bottle down next to the wine rack",
  put(O("wine bottle"), nxt(O("wine rack"))),
  scene=S(o("wine-bottle_1", 0.35, 0.3), R("wine-rack_1", 0.6, -0.2, size=(0.3, 0.2, 0.2))),
  out=["wine-bottle_1", "wine-rack_1"],
  note="set X down beside / next to Y = put, placeable next_to")
I("grab the sponge and chuck it in the sink",
  put(O("sponge"), in_(O("sink"))), cls="pronoun",
  scene=S(o("sponge_1", 0.35, 0.3, "yellow"), R("sink_1", 0.6, -0.2, size=(0.4, 0.35, 0.15))), out=["sponge_1", "sink_1"],
  note="'it' is the held sponge; chuck X in Y = put")

# ----------------------------------------------------------------------------- verb-unsupported
sec(H, "verb-unsupported", B, first=101)
I("push the red block to the back left corner", err=True,
  note="push is unsupported and nothing else is asked")
I("open up the door of the microwave", err=True, note="open is unsupported")
I("put the sponge in the sink and then turn on the faucet",
  put(O("sponge"), in_(O("sink"))), top=["turn on the faucet"],
  scene=S(o("sponge_1", 0.35, 0.3, "green"), o("towel_1", 0.35, 0.1),
          R("sink_1", 0.6, -0.2, size=(0.4, 0.35, 0.15))),
  out=["sponge_1", "sink_1"], note="the trailing unsupported step is a top-level span; the put does not depend on it")
I("stir the pot with the ladle", err=True, note="stir is unsupported")
I("open the middle drawer and put the spoon inside", err=True,
  note="the put depends on the unsupported open (inside = in the drawer just opened): an error")
I("put the lid on the pot, then flip the switch",
  put(O("lid"), on(O("pot"))), top=["flip the switch"],
  scene=S(o("lid_1", 0.35, 0.3, size=(0.18, 0.18, 0.02)), R("pot_1", 0.6, -0.2)),
  out=["lid_1", "pot_1"], note="flip the switch is unsupported and independent: a top-level span, the put executes")
I("unplug the kettle", err=True, note="unplug is unsupported")

# ----------------------------------------------------------------------------- relation
sec(H, "relation", B, first=101)
I("place the red cup to the right of the plate",
  put(O("cup", "red"), right(O("plate"))),
  scene=S(o("cup_1", 0.35, 0.3, "red"), o("cup_2", 0.35, 0.1, "blue"), R("plate_1", 0.6, -0.15), cam=False),
  out=["cup_1", "plate_1"], note="placeable right_of the plate; robot frame only")
I("move the apple in front of the bowl",
  put(O("apple"), front(O("bowl"))),
  scene=S(o("apple_1", 0.35, 0.3, "red"), o("pear_1", 0.35, 0.1), R("bowl_1", 0.65, -0.15), cam=False),
  out=["apple_1", "bowl_1"], note="move X in front of Y = put, placeable in_front_of; robot frame only")
I("leave the banana right next to the fruit bowl",
  put(O("banana"), nxt(O("fruit bowl"))),
  scene=S(o("banana_1", 0.35, 0.3), o("pear_1", 0.35, 0.05),
          R("fruit-bowl_1", 0.6, -0.2, size=(0.25, 0.25, 0.08)), cam=False),
  out=["banana_1", "fruit-bowl_1"], note="'leave X next to Y' with a destination = put, placeable next_to")

# ----------------------------------------------------------------------------- coordination / plural / ellipsis
sec(H, "coordination", B, first=101)
I("put the ketchup and the mustard in the basket",
  put(O("ketchup"), in_(O("basket"))), put(O("mustard"), in_(O("basket"))),
  scene=S(o("ketchup_1", 0.35, 0.3), o("mustard_1", 0.35, 0.1), R("basket_1", 0.6, -0.2), cam=False),
  out=["ketchup_1", "basket_1", "mustard_1", "basket_1"], note="a shared destination repeated on each pair's place")
I("place the bbq sauce and the tomato sauce onto the tray",
  put(O("bbq sauce"), on(O("tray"))), put(O("tomato sauce"), on(O("tray"))),
  scene=S(o("bbq-sauce_1", 0.35, 0.3), o("tomato-sauce_1", 0.35, 0.15), R("tray_1", 0.6, -0.2), cam=False),
  out=["bbq-sauce_1", "tray_1", "tomato-sauce_1", "tray_1"], note="two puts onto the one tray")
I("put the mug in the drawer and the bowl on the shelf",
  put(O("mug"), in_(O("drawer"))), put(O("bowl"), on(O("shelf"))),
  scene=S(o("mug_1", 0.35, 0.3, "white"), o("bowl_1", 0.35, 0.05, "white"), R("drawer_1", 0.65, 0.25),
          R("shelf_1", 0.65, -0.25, size=(0.3, 0.4, 0.02))),
  out=["mug_1", "drawer_1", "bowl_1", "shelf_1"], note="two puts with their own destinations")
sec(H, "plural", B, first=101)
I("put all the blocks in the bin",
  put(O("block", n="all"), in_(O("bin"))),
  scene=S(*row("block", 3, x=0.35, colors=["red", "green", "blue"]), R("bin_1", 0.7, 0.0, size=(0.25, 0.25, 0.3))),
  out=[["block_1", "block_2", "block_3"], "bin_1"] * 3, note="plural put: one pair per member")
I("put both of the yellow bowls on the wooden tray",
  put(O("bowl", "yellow", n=2), on(O("tray", m="wood"))),
  scene=S(o("bowl_1", 0.35, 0.3, "yellow"), o("bowl_2", 0.35, 0.1, "yellow"), o("bowl_3", 0.35, -0.1, "blue"),
          R("tray_1", 0.7, -0.1, material="wood", size=(0.3, 0.35, 0.03))),
  out=[["bowl_1", "bowl_2"], "tray_1", ["bowl_1", "bowl_2"], "tray_1"], note="both = count 2, the two yellow ones")
sec(H, "ellipsis", B, first=101)
I("put the apple in the basket, then the peach too",
  put(O("apple"), in_(O("basket"))), put(O("peach"), in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.3), o("peach_1", 0.35, 0.1), R("basket_1", 0.6, -0.2), cam=False),
  out=["apple_1", "basket_1", "peach_1", "basket_1"], note="'too' = the previous destination")
I("the grasped object goes on the plate",
  place(HELD, on(O("plate"))), cls="pronoun",
  scene=S(o("mug_1", 0.3, 0.0, "white", z=0.35), R("plate_1", 0.6, -0.2), o("mug_2", 0.5, 0.25, "white"), held="mug_1",
          cam=False), out=["plate_1"], note="the grasped object = held; X goes on Y = place it")

# ----------------------------------------------------------------------------- ordinal / superlative / typo / correction
sec(H, "ordinal", B, first=101)
I("pick up the second can from the left and put it on the plate",
  put(O("can"), on(O("plate")), af=[("leftmost", 2)]),
  scene=S(*row("can", 3, x=0.35, colors=["red", "red", "red"]), R("plate_1", 0.65, 0.0), cam=False),
  out=["can_2", "plate_1"], note="second from the left in the robot frame: can_2")
sec(H, "superlative", B, first=101)
I("place the smallest block on top of the biggest block",
  put(O("block"), on(O("block")), af=["smallest"], daf=["largest"]),
  scene=S(o("block_1", 0.35, 0.3, size=(0.03, 0.03, 0.03)), o("block_2", 0.35, 0.05),
          R("block_3", 0.6, -0.2, size=(0.1, 0.1, 0.1)), cam=False),
  out=["block_1", "block_3"], note="smallest picked, largest is the destination (anchor-free on the place)")
sec(H, "typo", B, first=101)
I("plase the alphabet soup in teh basket",
  put(O("alphabet soup"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.35, 0.3), o("soup-can_1", 0.35, 0.1), R("basket_1", 0.6, -0.2), cam=False),
  out=["alphabet-soup_1", "basket_1"], note="place, the corrected")
I("put the blak bowl on the plaet",
  put(O("bowl", "black"), on(O("plate"))),
  scene=S(o("bowl_1", 0.35, 0.3, "black"), o("bowl_2", 0.35, 0.05, "white"), R("plate_1", 0.6, -0.2), cam=False),
  out=["bowl_1", "plate_1"], note="black, plate corrected")
sec(H, "correction", B, first=101)
I("put the mustard, sorry the ketchup, in the basket",
  put(O("ketchup"), in_(O("basket"))),
  scene=S(o("mustard_1", 0.35, 0.3), o("ketchup_1", 0.35, 0.1), R("basket_1", 0.6, -0.2), cam=False),
  out=["ketchup_1", "basket_1"], note="the retracted mustard is not represented")
sec(H, "politeness", B, first=101)
I("Would you kindly pick up the milk carton and place it in the basket, thanks",
  put(O("milk carton"), in_(O("basket"))),
  scene=S(o("milk-carton_1", 0.35, 0.3, size=(0.07, 0.07, 0.2)), o("orange-juice_1", 0.35, 0.1),
          R("basket_1", 0.6, -0.2), cam=False), out=["milk-carton_1", "basket_1"],
  note="a human paraphrase of a pick-and-place task: politeness consumed")
