"""Heldout5 split, part E (F7): the benchmark-paraphrase-4 voice (task language in the style
of BridgeData V2 / DROID / Open-X, SayCan, TEACh, RoboVQA and LIBERO-90's long scenes,
reworded by hand) and the formal-academic voice (a researcher writing a precise,
long-winded instruction). Conventions: see items_heldout5_d.py's docstring (and the
README: a table region as a source or a destination takes `on` whatever the preposition,
"in the back left corner" included).
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout5"
BP = "benchmark-paraphrase-4"
FA = "formal-academic"


def table():
    """The work surface as a scene object (x 0..1, y -0.6..0.6, top at z 0)."""
    return o("table_1", 0.5, 0.0, z=-0.01, graspable=False)


def basket(x=0.6, y=-0.3):
    return o("basket_1", x, y, receptacle=True)


# --------------------------------------------------------------- plain
sec(H, "plain", BP, first=101)
I("set the spoon inside the pot", put(O("spoon"), in_(O("pot"))),
  scene=S(o("spoon_1", 0.4, 0.25), o("pot_1", 0.55, -0.2, receptacle=True)), out=["spoon_1", "pot_1"],
  note="'inside' = in; one spoon, one pot")
I("transfer the red pepper onto the plate", put(O("pepper", c="red"), on(O("plate"))),
  scene=S(o("pepper_1", 0.4, 0.25, "red"), o("pepper_2", 0.4, 0.05, "green"), o("plate_1", 0.6, -0.25)),
  out=["pepper_1", "plate_1"], note="transfer = put; the green pepper stays")
I("lift the carrot out of the drawer", pick(O("carrot"), in_(O("drawer"))),
  scene=S(o("drawer_1", 0.5, 0.2, receptacle=True, graspable=False), o("carrot_1", 0.5, 0.2, z=0.025),
          o("carrot_2", 0.45, -0.2)), out=["carrot_1"],
  note="'out of' a container = in; carrot_1 lies in the (open, table-level) drawer")
I("bring me a soda can", pick(O("soda can")),
  scene=S(o("soda-can_1", 0.45, 0.15), o("water-bottle_1", 0.45, -0.15, size=(0.07, 0.07, 0.24))), out=["soda-can_1"],
  note="'bring me' = pick (handing over is the pick)")
I("place the potato in the bowl", put(O("potato"), in_(O("bowl"))),
  scene=S(o("potato_1", 0.4, 0.2), o("bowl_1", 0.55, -0.2)), out=["potato_1", "bowl_1"], note="plain put")
I("drop the tennis ball into the bin", put(O("tennis ball"), in_(O("bin"))),
  scene=S(o("tennis-ball_1", 0.4, 0.2, size=(0.07, 0.07, 0.07)), o("bin_1", 0.55, -0.25, size=(0.25, 0.25, 0.2), receptacle=True)),
  out=["tennis-ball_1", "bin_1"], note="drop ... into = put in")
I("put the marker in the mug", put(O("marker"), in_(O("mug"))),
  scene=S(o("marker_1", 0.4, 0.2), o("mug_1", 0.55, -0.2, receptacle=True)), out=["marker_1", "mug_1"],
  note="marker .02 wide fits the .09 mug")
I("stack the green block on top of the yellow block", put(O("block", c="green"), on(O("block", c="yellow"))),
  scene=S(o("block_1", 0.45, 0.2, "green"), o("block_2", 0.45, 0.0, "yellow", receptacle=True), o("block_3", 0.45, -0.2, "red")),
  out=["block_1", "block_2"], note="'stack X on top of Y' = put on; same footprint")
I("Task: place the black bowl on the plate", put(O("bowl", c="black"), on(O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.25, "black"), o("bowl_2", 0.4, 0.0, "white"), o("plate_1", 0.6, -0.25)),
  out=["bowl_1", "plate_1"], note="'Task:' is a label, consumed")
I("move the pot to the sink", put(O("pot"), in_(O("sink"))),
  scene=S(o("pot_1", 0.4, 0.2), o("sink_1", 0.55, -0.25, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["pot_1", "sink_1"], note="'to' a container = in; pot .2 fits .3")
I("take the lid off the pot", pick(O("lid"), on(O("pot"))),
  scene=S(o("pot_1", 0.5, 0.2), o("lid_1", 0.5, 0.2, z=0.13, size=(0.2, 0.2, 0.02)), o("lid_2", 0.45, -0.25, size=(0.2, 0.2, 0.02))),
  out=["lid_1"], note="'off Y' with Y a support-like holder = on; lid_1 rests on the pot (pot top .12)")
I("KITCHEN_SCENE4: put the wine bottle on top of the cabinet", put(O("wine bottle"), on(O("cabinet"))),
  scene=S(o("wine-bottle_1", 0.4, 0.25), o("cabinet_1", 0.65, -0.25, graspable=False)),
  out=["wine-bottle_1", "cabinet_1"], note="scene label consumed; 'on top of' = on")

sec(H, "plain", FA, first=101)
I("I would ask that you retrieve the stapler from the tray.", pick(O("stapler"), on(O("tray"))),
  scene=S(o("tray_1", 0.5, 0.2), o("stapler_1", 0.5, 0.2, z=0.07, size=(0.15, 0.05, 0.08)),
          o("stapler_2", 0.45, -0.25, size=(0.15, 0.05, 0.08))), out=["stapler_1"],
  note="request frame consumed; 'from Y' with Y a support = on; stapler_1 rests on the tray, stapler_2 does not")
I("Please proceed to place the ceramic mug upon the saucer.", put(O("mug", m="ceramic"), on(O("saucer"))),
  scene=S(o("mug_1", 0.4, 0.25, material="ceramic"), o("mug_2", 0.4, 0.05, material="glass"),
          o("saucer_1", 0.6, -0.25, size=(0.15, 0.15, 0.02), receptacle=True)), out=["mug_1", "saucer_1"],
  note="'please proceed to' is a request frame; 'upon' = on")
I("The objective is to deposit the apple into the wicker basket.", put(O("apple"), in_(O("basket", m="wicker"))),
  scene=S(o("apple_1", 0.4, 0.2), o("basket_1", 0.6, -0.25, material="wicker", receptacle=True)),
  out=["apple_1", "basket_1"], note="request frame; deposit = put; wicker as a material")

# --------------------------------------------------------------- relation
sec(H, "relation", BP, first=101)
I("pick up the bowl next to the cookie box and place it on the plate",
  put(O("bowl"), on(O("plate")), nxt(O("cookie box"))),
  scene=S(o("cookie-box_1", 0.4, 0.3), o("bowl_1", 0.4, 0.16), o("bowl_2", 0.4, -0.1), o("plate_1", 0.65, -0.3)),
  out=["bowl_1", "plate_1"], note="bowl_1 is 2.5 cm from the cookie box; bowl_2 is 20 cm away")
I("put the cup that is left of the plate into the basket", put(O("cup"), in_(O("basket")), left(O("plate"))),
  scene=S(o("plate_1", 0.4, 0.0), o("cup_1", 0.4, 0.2), o("cup_2", 0.4, -0.2), basket(0.7, 0.0), cam=False),
  out=["cup_1", "basket_1"], note="robot only: left = +y")
I("grab the can in front of the microwave", pick(O("can"), front(O("microwave"))),
  scene=S(o("microwave_1", 0.7, 0.1, graspable=False), o("can_1", 0.45, 0.1), o("can_2", 0.45, -0.3), cam=False),
  out=["can_1"], note="robot only: can_1 is nearer the robot than the microwave, straight ahead of it")
I("put the sponge that is on the tray into the sink", put(O("sponge"), in_(O("sink")), on(O("tray"))),
  scene=S(o("tray_1", 0.4, 0.25), o("sponge_1", 0.4, 0.25, z=0.045), o("sponge_2", 0.4, -0.05),
          o("sink_1", 0.65, -0.25, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["sponge_1", "sink_1"], note="sponge_1 lies on the tray")

sec(H, "relation", FA, first=101)
I("Kindly relocate the mug situated to the left of the kettle onto the tray.",
  put(O("mug"), on(O("tray")), left(O("kettle"))),
  scene=S(o("kettle_1", 0.4, 0.0, size=(0.16, 0.16, 0.2)), o("mug_1", 0.4, 0.2), o("mug_2", 0.4, -0.2),
          o("tray_1", 0.7, 0.0), cam=False), out=["mug_1", "tray_1"], note="robot only; relocate = put")
I("Retrieve the pen that lies between the notebook and the laptop.", pick(O("pen"), *between(O("notebook"), O("laptop"))),
  scene=S(o("notebook_1", 0.45, 0.3, size=(0.2, 0.15, 0.02)), o("pen_1", 0.45, 0.12, size=(0.14, 0.01, 0.01)),
          o("laptop_1", 0.5, -0.12, size=(0.3, 0.22, 0.02)), o("pen_2", 0.35, -0.4, size=(0.14, 0.01, 0.01))),
  out=["pen_1"], note="pen_1 lies on the line between the two")

# --------------------------------------------------------------- region
sec(H, "region", BP, first=101)
I("pick up the mug from the table center", pick(O("mug"), on(T("center"))),
  scene=S(table(), o("mug_1", 0.5, 0.0), o("mug_2", 0.2, 0.45)), out=["mug_1"],
  note="table centre third: x 0.33..0.67, y -0.2..0.2; mug_1 in it, mug_2 not")
I("move the banana to the right side of the table", put(O("banana"), on(T("right"))),
  scene=S(table(), o("banana_1", 0.45, 0.3), cam=False), out=["banana_1", "table_1"],
  note="robot only; the region destination is the table")
I("grab the bottle on the left side of the table", pick(O("bottle"), on(T("left"))),
  scene=S(table(), o("bottle_1", 0.5, 0.35), o("bottle_2", 0.5, -0.35)), out=["defer"],
  note="no cue, camera across: the robot's left half holds bottle_1, the camera's bottle_2")
I("put the lemon in the back left corner of the table", put(O("lemon"), on(T("back_left"))),
  scene=S(table(), o("lemon_1", 0.3, -0.2), cam=False), out=["lemon_1", "table_1"], note="robot only")

sec(H, "region", FA, first=101)
I("Please retrieve the block located in the front right quadrant of the workbench, as seen from the robot.",
  pick(O("block"), on(T("front_right")), cue="robot"),
  scene=S(table(), o("block_1", 0.2, -0.35), o("block_2", 0.8, -0.35), o("block_3", 0.2, 0.35)), out=["block_1"],
  note="a workbench region is a table region; 'quadrant' = corner; robot front-right = small x, -y")

# --------------------------------------------------------------- part
sec(H, "part", BP, first=101)
CADDY = [o("caddy_1", 0.6, -0.2, size=(0.44, 0.22, 0.1), graspable=False),
         o("compartment_1", 0.5, -0.2, part="front compartment", part_of="caddy_1", size=(0.2, 0.2, 0.09), z=0.05,
           graspable=False, receptacle=True),
         o("compartment_2", 0.7, -0.2, part="back compartment", part_of="caddy_1", size=(0.2, 0.2, 0.09), z=0.05,
           graspable=False, receptacle=True)]
I("pick the book up and put it in the back compartment of the caddy",
  put(O("book"), in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("book_1", 0.4, 0.25), *CADDY), out=["book_1", "compartment_2"],
  note="book .14 wide fits the .2 compartment")
I("put the marker into the front compartment", put(O("marker"), in_(O("compartment", part="front compartment"))),
  scene=S(o("marker_1", 0.35, 0.25), *CADDY), out=["marker_1", "compartment_1"], note="part without its parent named")
CAB = [o("cabinet_1", 0.7, 0.2, size=(0.3, 0.32, 0.4), graspable=False),
       o("drawer_1", 0.7, 0.2, part="top drawer", part_of="cabinet_1", size=(0.28, 0.3, 0.1), z=0.33,
         graspable=False, receptacle=True),
       o("drawer_2", 0.7, 0.2, part="bottom drawer", part_of="cabinet_1", size=(0.28, 0.3, 0.1), z=0.1,
         graspable=False, receptacle=True)]
I("put the black bowl into the cabinet's bottom drawer",
  put(O("bowl", c="black"), in_(O("drawer", part="bottom drawer", of=O("cabinet")))),
  scene=S(o("bowl_1", 0.4, -0.1, "black"), o("bowl_2", 0.4, -0.35, "white"), *CAB), out=["bowl_1", "drawer_2"],
  note="bowl .13 fits the drawer's .28")
I("take the spatula out of the top drawer", pick(O("spatula"), in_(O("drawer", part="top drawer"))),
  scene=S(*CAB, o("spatula_1", 0.7, 0.2, z=0.3, size=(0.25, 0.06, 0.02)), o("spatula_2", 0.4, -0.2, size=(0.25, 0.06, 0.02))),
  out=["spatula_1"], note="spatula_1 lies in the top drawer (bottom .29 inside .28-.38)")
STOVE = [o("stove_1", 0.6, -0.15, graspable=False),
         o("burner_1", 0.55, -0.05, part="front burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
         o("burner_2", 0.68, -0.25, part="back burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)]
I("move the kettle onto the back burner", put(O("kettle"), on(O("burner", part="back burner"))),
  scene=S(o("kettle_1", 0.35, 0.3, size=(0.16, 0.16, 0.2)), *STOVE), out=["kettle_1", "burner_2"],
  note="kettle .16 on a .15 burner: the support carries well over 30 %")

sec(H, "part", FA, first=101)
I("The frying pan ought to be transferred to the front burner of the stove.",
  put(O("frying pan"), on(O("burner", part="front burner", of=O("stove")))),
  scene=S(o("frying-pan_1", 0.35, 0.3), *STOVE), out=["frying-pan_1", "burner_1"],
  note="'ought to be transferred to' = put; a passive request; 'to' a support = on")

# --------------------------------------------------------------- multiword
sec(H, "multiword", BP, first=101)
I("put the cream cheese box in the basket", put(O("cream cheese box"), in_(O("basket"))),
  scene=S(o("cream-cheese-box_1", 0.4, 0.25), o("butter_1", 0.4, 0.05), basket()), out=["cream-cheese-box_1", "basket_1"],
  note="multi-word name")
I("place the chocolate pudding to the right of the plate", put(O("chocolate pudding"), right(O("plate"))),
  scene=S(o("chocolate-pudding_1", 0.4, 0.3), o("plate_1", 0.55, -0.05), cam=False),
  out=["chocolate-pudding_1", "plate_1"], note="robot only; directional destination")
I("hand me the dish soap bottle", pick(O("dish soap bottle")),
  scene=S(o("dish-soap-bottle_1", 0.45, 0.2, size=(0.07, 0.05, 0.22)), o("bottle_1", 0.45, -0.2)), out=["dish-soap-bottle_1"],
  note="'dish soap bottle' is one name; the plain bottle is another category")
I("put the coffee mug on the coaster", put(O("coffee mug"), on(O("coaster"))),
  scene=S(o("coffee-mug_1", 0.4, 0.2), o("coaster_1", 0.55, -0.2, size=(0.1, 0.1, 0.01), receptacle=True)),
  out=["coffee-mug_1", "coaster_1"], note="coaster .1 carries the .09 mug")

sec(H, "multiword", FA, first=101)
I("Would you be so kind as to relocate the measuring cup into the mixing bowl?",
  put(O("measuring cup"), in_(O("mixing bowl"))),
  scene=S(o("measuring-cup_1", 0.4, 0.2, size=(0.08, 0.08, 0.08)), o("mixing-bowl_1", 0.55, -0.2, size=(0.25, 0.25, 0.12), receptacle=True)),
  out=["measuring-cup_1", "mixing-bowl_1"], note="politeness frame; two multi-word names")

# --------------------------------------------------------------- verb
sec(H, "verb", BP, first=101)
I("stow the scissors in the drawer", put(O("scissors"), in_(O("drawer"))),
  scene=S(o("scissors_1", 0.4, 0.25), o("drawer_1", 0.55, -0.2, receptacle=True, graspable=False)),
  out=["scissors_1", "drawer_1"], note="stow = put")
I("fetch the sponge", pick(O("sponge")),
  scene=S(o("sponge_1", 0.45, 0.1), o("cup_1", 0.45, -0.2)), out=["sponge_1"], note="fetch = pick")
I("relocate the pear to the bowl", put(O("pear"), in_(O("bowl"))),
  scene=S(o("pear_1", 0.4, 0.2), o("bowl_1", 0.55, -0.2)), out=["pear_1", "bowl_1"], note="relocate = put; 'to' a bowl = in")
I("pack the toy car into the box", put(O("toy car"), in_(O("box"))),
  scene=S(o("toy-car_1", 0.4, 0.25), o("box_1", 0.55, -0.2, size=(0.25, 0.2, 0.12), receptacle=True)),
  out=["toy-car_1", "box_1"], note="pack into = put in")

sec(H, "verb", FA, first=101)
I("Retrieve the glass and deposit it upon the tray.", put(O("glass"), on(O("tray"))),
  scene=S(o("glass_1", 0.4, 0.25), o("tray_1", 0.6, -0.2)), out=["glass_1", "tray_1"], note="retrieve = pick; deposit = place")
I("Position the lime adjacent to the lemon.", put(O("lime"), nxt(O("lemon"))),
  scene=S(o("lime_1", 0.4, 0.25), o("lemon_1", 0.55, -0.2)), out=["lime_1", "lemon_1"],
  note="position = put; 'adjacent to' = next_to")

# --------------------------------------------------------------- coordination
sec(H, "coordination", BP, first=101)
I("put the ketchup in the basket and the butter on the tray",
  put(O("ketchup"), in_(O("basket"))), put(O("butter"), on(O("tray"))),
  scene=S(o("ketchup_1", 0.35, 0.3), o("butter_1", 0.35, 0.1), basket(0.6, -0.3), o("tray_1", 0.65, 0.2)),
  out=["ketchup_1", "basket_1", "butter_1", "tray_1"], note="two puts, the verb shared")
I("place the milk and the orange juice in the basket", put(O("milk"), in_(O("basket"))),
  put(O("orange juice"), in_(O("basket"))),
  scene=S(o("milk_1", 0.35, 0.3), o("orange-juice_1", 0.35, 0.1), basket(0.6, -0.25)),
  out=["milk_1", "basket_1", "orange-juice_1", "basket_1"],
  note="shared destination repeated on each place (convention of part D)")
I("give me the apple and the banana", pick(O("apple")), pick(O("banana")),
  scene=S(o("apple_1", 0.45, 0.2), o("banana_1", 0.45, -0.2)), out=["apple_1", "defer"],
  note="one gripper: the second pick without a place in between defers")

sec(H, "coordination", FA, first=101)
I("Place the fork and the knife, respectively, to the left and to the right of the plate.",
  put(O("fork"), left(O("plate"))), put(O("knife"), right(O("plate"))),
  scene=S(o("fork_1", 0.35, 0.3), o("knife_1", 0.35, -0.3), o("plate_1", 0.6, 0.0), cam=False),
  out=["fork_1", "plate_1", "knife_1", "plate_1"], note="'respectively' pairs them in order; robot only")

# --------------------------------------------------------------- plural
sec(H, "plural", BP, first=101)
I("place the two mugs on the tray", put(O("mug", n=2), on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.25), o("mug_2", 0.35, 0.0), o("tray_1", 0.65, -0.2)),
  out=[["mug_1", "mug_2"], "tray_1", ["mug_1", "mug_2"], "tray_1"], note="count 2, exactly two mugs")
I("take all of the red blocks and put them in the bowl", put(O("block", c="red", n="all"), in_(O("bowl"))),
  scene=S(o("block_1", 0.35, 0.3, "red"), o("block_2", 0.35, 0.1, "blue"), o("block_3", 0.35, -0.1, "red"),
          o("bowl_1", 0.6, -0.3)), out=[["block_1", "block_3"], "bowl_1", ["block_1", "block_3"], "bowl_1"],
  note="'them' = the held blocks; the blue one stays")
I("put the three cups in the sink", put(O("cup", n=3), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.3), o("cup_2", 0.35, 0.1), o("sink_1", 0.6, -0.25, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["defer"], note="three cups asked for, two in the scene: clarify")

sec(H, "plural", FA, first=101)
I("It is requested that the robot transfer each of the apples into the basket.",
  put(O("apple", n="all"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.3), o("apple_2", 0.35, 0.1), basket(0.6, -0.25)),
  out=[["apple_1", "apple_2"], "basket_1", ["apple_1", "apple_2"], "basket_1"],
  note="'each of the X' = count all (like 'every X'); request frame consumed")

# --------------------------------------------------------------- ellipsis
sec(H, "ellipsis", BP, first=101)
I("put the apple in the bowl and the pear too", put(O("apple"), in_(O("bowl"))), put(O("pear"), in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.3), o("pear_1", 0.35, 0.1), o("bowl_1", 0.6, -0.1, size=(0.18, 0.18, 0.07)),
          o("bowl_2", 0.6, -0.35, size=(0.18, 0.18, 0.07))), out=["apple_1", "defer"],
  note="the apple is unique and its pick executes; two equal bowls make 'the bowl' ambiguous: the place defers")
I("move the fork to the left of the plate, then the knife to its right",
  put(O("fork"), left(O("plate"))), put(O("knife"), right(DEST)),
  scene=S(o("fork_1", 0.35, 0.3), o("knife_1", 0.35, -0.3), o("plate_1", 0.6, 0.0), cam=False),
  out=["fork_1", "plate_1", "knife_1", "plate_1"], note="'its right' = right of the previous destination; robot only")
I("place the lemon on the plate, and the lime as well", put(O("lemon"), on(O("plate"))), put(O("lime"), on(DEST)),
  scene=S(o("lemon_1", 0.35, 0.3), o("lime_1", 0.35, 0.1), o("plate_1", 0.6, -0.25)),
  out=["lemon_1", "plate_1", "lime_1", "plate_1"], note="'as well' = the same destination")

sec(H, "ellipsis", FA, first=101)
I("Place the spoon in the cup; subsequently, do the same with the straw.",
  put(O("spoon"), in_(O("cup"))), put(O("straw"), in_(DEST)),
  scene=S(o("spoon_1", 0.35, 0.3), o("straw_1", 0.35, 0.1, size=(0.2, 0.01, 0.01)), o("cup_1", 0.6, -0.2, receptacle=True)),
  out=["spoon_1", "cup_1", "straw_1", "cup_1"],
  note="'do the same with X' repeats the put with the same destination (like 'X too')")

# --------------------------------------------------------------- pronoun
sec(H, "pronoun", BP, first=101)
I("pick up the sponge and drop it in the sink", put(O("sponge"), in_(O("sink"))),
  scene=S(o("sponge_1", 0.4, 0.25), o("sink_1", 0.6, -0.25, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["sponge_1", "sink_1"], note="'it' = the held sponge")
I("grab the lid, then set it on the pot", put(O("lid"), on(O("pot"))),
  scene=S(o("lid_1", 0.35, 0.3, size=(0.2, 0.2, 0.02)), o("pot_1", 0.6, -0.2, receptacle=True)),
  out=["lid_1", "pot_1"], note="'it' = the lid")

sec(H, "pronoun", FA, first=101)
I("Having grasped the yellow cube, deposit it within the green bowl.", put(O("cube", c="yellow"), in_(O("bowl", c="green"))),
  scene=S(o("cube_1", 0.35, 0.3, "yellow"), o("cube_2", 0.35, 0.1, "red"), o("bowl_1", 0.6, -0.1, "green"),
          o("bowl_2", 0.6, -0.35, "blue")), out=["cube_1", "bowl_1"], note="'having grasped X' = pick X; 'within' = in")

# --------------------------------------------------------------- cue-scope
sec(H, "cue-scope", BP, first=101)
I("from the robot's point of view, move the left cup onto the right plate",
  put(O("cup"), on(O("plate")), af=["leftmost"], daf=["rightmost"], cue="robot"),
  scene=S(o("cup_1", 0.35, 0.3), o("cup_2", 0.35, 0.1), o("plate_1", 0.65, 0.2), o("plate_2", 0.65, -0.25)),
  out=["cup_1", "plate_2"], note="a sentence cue covers both primitives: robot left = cup_1, robot right plate = plate_2")

sec(H, "cue-scope", FA, first=101)
I("Take the second bowl from the left and place it in the right basket, both as seen from my side.",
  put(O("bowl"), in_(O("basket")), af=[("leftmost", 2)], daf=["rightmost"], cue="user"),
  scene=S(*row("bowl", 3, x=0.35, dy=-0.2), o("basket_1", 0.7, 0.3, receptacle=True), o("basket_2", 0.7, -0.3, receptacle=True),
          user=True),
  out=["bowl_2", "basket_1"],
  note="the cue covers both; user across: 2nd of three from either end = bowl_2; user right = +y = basket_1")

# --------------------------------------------------------------- frame-conflict
sec(H, "frame-conflict", FA, first=101)
I("Select the rightmost beaker relative to my frame of reference, that is, the robot's frame of reference.",
  pick(O("beaker"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(*row("beaker", 3, size=(0.07, 0.07, 0.1)), user=True), out=["defer"],
  note="two frames stated for one side (user and robot disagree across the table): clarify")

sec(H, "frame-conflict", BP, first=101)
I("pick the front block from the camera view, robot view", pick(O("block"), af=["frontmost"], conflict=["camera", "robot"]),
  scene=S(*col("block", 3, x0=0.3, dx=0.15)), out=["defer"], note="two frames: camera front = far side, robot front = near side")

# --------------------------------------------------------------- verb-unsupported
sec(H, "verb-unsupported", BP, first=101)
I("open up the cabinet's top drawer", err=True, scene=S(*CAB), out=["defer"], note="open is unsupported; nothing else asked")
I("switch the burner on and set the kettle on it", err=True,
  scene=S(o("kettle_1", 0.35, 0.3, size=(0.16, 0.16, 0.2)), *STOVE), out=["defer"],
  note="the put depends on the unsupported action: the whole instruction is an error")
I("put the bowl in the drawer and close it", put(O("bowl"), in_(O("drawer"))), top=["close it"],
  scene=S(o("bowl_1", 0.4, 0.25), o("drawer_1", 0.6, -0.2, receptacle=True, graspable=False)), out=["bowl_1", "drawer_1"],
  note="the trailing unsupported clause is a top-level span; the put does not depend on it")
I("wipe down the counter", err=True, scene=S(o("sponge_1", 0.45, 0.1)), out=["defer"], note="wipe is unsupported")
I("slice the bread", err=True, scene=S(o("bread_1", 0.45, 0.0, size=(0.2, 0.1, 0.08)), o("knife_1", 0.45, -0.25)),
  out=["defer"], note="slice is unsupported")
I("pour the water into the cup", err=True, note="pour is unsupported")

sec(H, "verb-unsupported", FA, first=101)
I("Kindly rotate the jar by ninety degrees.", err=True, scene=S(o("jar_1", 0.45, 0.0)), out=["defer"],
  note="rotate is no supported action")

# --------------------------------------------------------------- unparsed
sec(H, "unparsed", BP, first=101)
I("put the mug with the chipped handle in the sink", put(O("mug"), in_(O("sink")), un=["chipped handle"]),
  scene=S(o("mug_1", 0.35, 0.3), o("mug_2", 0.35, 0.1), o("sink_1", 0.6, -0.25, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)),
  out=["defer"], note="'with the chipped handle' cannot be carried: reported, clarify")
I("pick up the half-eaten apple", pick(O("apple"), un=["half-eaten"]),
  scene=S(o("apple_1", 0.45, 0.2), o("apple_2", 0.45, -0.2)), out=["defer"], note="state modifier reported")

sec(H, "unparsed", FA, first=101)
I("Retrieve the beaker that was most recently used.", pick(O("beaker"), un=["recently used"]),
  scene=S(*row("beaker", 2, dy=-0.3, size=(0.07, 0.07, 0.1))), out=["defer"],
  note="history modifier cannot be carried ('most' is a function word: the span starts at 'recently')")
I("Place the flask containing the clear solution on the rack.",
  put(O("flask"), on(O("rack")), un=["containing the clear solution"]),
  scene=S(o("flask_1", 0.35, 0.25, size=(0.08, 0.08, 0.15)), o("flask_2", 0.35, 0.0, size=(0.08, 0.08, 0.15)), o("rack_1", 0.65, -0.25)),
  out=["defer"], note="contents clause reported ('clear' describes the contents): clarify")
