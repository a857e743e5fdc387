"""Heldout4 split (session 5; tuned on after its first run), part B (author F4): negation,
exclusion, "the other", self-corrections, attributes, multi-word names, object parts.
Conventions: data/corpus/README.md."""

from build import I, sec
from kit import *

H = "heldout4"

# --------------------------------------------------------------- negation
sec(H, "negation", "hotel-housekeeping")
I("Grab a towel, not the white one.", pick(O("towel", ex=[X("white")])),
  scene=S(o("towel_1", 0.5, 0.25, "white", size=(0.2, 0.1, 0.04)), o("towel_2", 0.5, 0.0, "white", size=(0.2, 0.1, 0.04)),
          o("towel_3", 0.5, -0.25, "grey", size=(0.2, 0.1, 0.04))), out=["towel_3"],
  note="only towel_3 is not white")
I("Bring me the pillow that's not on the bed.", pick(O("pillow"), on(O("bed"), neg=True)),
  scene=S(o("bed_1", 0.7, 0.1, size=(0.4, 0.5, 0.1), graspable=False, receptacle=True),
          o("pillow_1", 0.7, 0.1, size=(0.15, 0.1, 0.06), z=0.13), o("pillow_2", 0.35, -0.3, size=(0.15, 0.1, 0.06))),
  out=["pillow_2"], note="pillow_1 lies on the bed (bottom at 0.10 m), pillow_2 on the table")

I("Hand me a hanger, but not one of the wooden ones.", pick(O("hanger", ex=[X(m="wood")])),
  scene=S(o("hanger_1", 0.5, 0.25, material="wood", size=(0.4, 0.02, 0.2)), o("hanger_2", 0.5, 0.0, material="wood", size=(0.4, 0.02, 0.2)),
          o("hanger_3", 0.5, -0.25, material="plastic", size=(0.4, 0.02, 0.2))), out=["hanger_3"],
  note="'wooden' = material wood; only the plastic hanger is left")

sec(H, "negation", "mechanic")
I("Hand me the socket that isn't in the tray.", pick(O("socket"), in_(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.5, 0.2), o("socket_1", 0.5, 0.2, size=(0.03, 0.03, 0.04), z=0.05),
          o("socket_2", 0.45, -0.15, size=(0.03, 0.03, 0.04)), o("socket_3", 0.6, -0.3, size=(0.03, 0.03, 0.04))),
  out=["defer"], note="socket_1 is in the tray; socket_2 and socket_3 are both outside it")

sec(H, "negation", "pharmacy")
I("Not the white bottle, the brown one.", pick(O("bottle", "brown", ex=[O("bottle", "white")])),
  scene=S(*row("bottle", 3, colors=["white", "brown", "white"])), out=["bottle_2"],
  note="a correction marked by 'not' stays an exclusion; bottle_2 is the only brown one")
I("Hand me a pill bottle, not the big one.", pick(O("pill bottle", ex=[X(s="large")])),
  scene=S(o("pill-bottle_1", 0.5, 0.2, size=(0.07, 0.07, 0.14), size_attr="large"),
          o("pill-bottle_2", 0.5, 0.0, size=(0.04, 0.04, 0.07), size_attr="small"),
          o("pill-bottle_3", 0.5, -0.2, size=(0.04, 0.04, 0.07), size_attr="small")),
  out=["defer"], note="'big' = large; two small pill bottles remain")

sec(H, "negation", "classroom")
I("Grab the scissors that aren't red.", pick(O("scissors", ex=[X("red")])),
  scene=S(o("scissors_1", 0.5, 0.15, "red"), o("scissors_2", 0.5, -0.15, "blue")), out=["scissors_2"],
  note="'scissors' is one object (a pair); a negated colour excludes scissors_1")

sec(H, "negation", "cafe-barista")
I("Grab the lid that's not on a cup.", pick(O("lid"), on(O("cup"), neg=True)),
  scene=S(o("cup_1", 0.5, 0.2), o("lid_1", 0.5, 0.2, size=(0.09, 0.09, 0.01), z=0.105),
          o("lid_2", 0.45, -0.2, size=(0.09, 0.09, 0.01))), out=["lid_2"],
  note="lid_1 sits on cup_1 (bottom at its rim, 0.10 m); lid_2 lies on the table")

I("grab the milk jug that isn't empty", pick(O("milk jug"), un=["empty"]),
  scene=S(o("milk-jug_1", 0.5, 0.15, size=(0.1, 0.1, 0.15)), o("milk-jug_2", 0.5, -0.15, size=(0.1, 0.1, 0.15))),
  out=["defer"], note="a negated modifier the program cannot carry: the modifier is reported, the jug never executes")

sec(H, "negation", "stage-crew")
I("Crew, the crown that's not on the cushion, please.", pick(O("crown"), on(O("cushion"), neg=True)),
  scene=S(o("cushion_1", 0.6, 0.2, "red", size=(0.3, 0.3, 0.08), receptacle=True),
          o("crown_1", 0.6, 0.2, "gold", size=(0.15, 0.15, 0.1), z=0.13),
          o("crown_2", 0.4, -0.25, "gold", size=(0.15, 0.15, 0.1))), out=["crown_2"],
  note="bare phrase = pick; crown_1 rests on the cushion")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", "hotel-housekeeping")
I("Take any of the towels except the blue ones.", pick(O("towel", ex=[X("blue")])),
  scene=S(o("towel_1", 0.5, 0.25, "blue", size=(0.2, 0.1, 0.04)), o("towel_2", 0.5, 0.0, "blue", size=(0.2, 0.1, 0.04)),
          o("towel_3", 0.5, -0.25, "white", size=(0.2, 0.1, 0.04))), out=["towel_3"],
  note="'any of the towels' is one towel (no count); only towel_3 is left")

sec(H, "exclusion", "mechanic")
I("Grab any wrench except the torque wrench.", pick(O("wrench", ex=[O("torque wrench")])),
  scene=S(o("torque-wrench_1", 0.5, 0.2, size=(0.3, 0.04, 0.03)), o("socket-wrench_1", 0.5, -0.15, size=(0.25, 0.04, 0.03))),
  out=["socket-wrench_1"], note="'wrench' is the head of both labels; excluding the torque wrench leaves one")

sec(H, "exclusion", "pharmacy")
I("Give me a bottle other than the vitamin bottle.", pick(O("bottle", ex=[O("vitamin bottle")])),
  scene=S(o("vitamin-bottle_1", 0.5, 0.2, size=(0.06, 0.06, 0.1)), o("pill-bottle_1", 0.5, -0.15, size=(0.05, 0.05, 0.09))),
  out=["pill-bottle_1"], note="'other than' = except; 'bottle' is the head of both labels")

sec(H, "exclusion", "classroom")
I("Pass me any marker except the black ones.", pick(O("marker", ex=[X("black")])),
  scene=S(*row("marker", 3, colors=["black", "black", "red"])), out=["marker_3"], note="marker_3 is the only non-black one")

I("Pass me a book, anything but the dictionary.", pick(O("book", ex=[O("dictionary")])),
  scene=S(o("book_1", 0.5, 0.15, "red"), o("dictionary_1", 0.5, -0.15, "blue", size=(0.25, 0.18, 0.06))),
  out=["book_1"], note="'anything but' = except; the book is the one that is not the dictionary")

sec(H, "exclusion", "cafe-barista")
I("grab any cup besides the paper one", pick(O("cup", ex=[X(m="paper")])),
  scene=S(o("cup_1", 0.5, 0.15, "white", material="paper"), o("cup_2", 0.5, -0.15, "white", material="ceramic")),
  out=["cup_2"], note="'besides the X' = except it; cup_1 is the paper one")

sec(H, "exclusion", "stage-crew")
I("Take any goblet except the gold one.", pick(O("goblet", ex=[X("gold")])),
  scene=S(o("goblet_1", 0.5, 0.15, "gold", size=(0.08, 0.08, 0.15)), o("goblet_2", 0.5, -0.15, "silver", size=(0.08, 0.08, 0.15))),
  out=["goblet_2"], note="goblet_2 is the only one not gold")

# --------------------------------------------------------------- the other
sec(H, "other", "hotel-housekeeping")
I("Put the white towel on the cart and the other towel in the hamper.",
  put(O("towel", "white"), on(O("cart"))), put(O("towel", other=True), in_(O("hamper"))),
  scene=S(o("towel_1", 0.4, 0.2, "white", size=(0.2, 0.1, 0.04)), o("towel_2", 0.4, -0.1, "blue", size=(0.2, 0.1, 0.04)),
          o("cart_1", 0.75, 0.3, size=(0.35, 0.3, 0.1), graspable=False, receptacle=True),
          o("hamper_1", 0.75, -0.3, size=(0.3, 0.3, 0.15), graspable=False, receptacle=True)),
  out=["towel_1", "cart_1", "towel_2", "hamper_1"], note="'the other towel' = not the one just moved")

sec(H, "other", "mechanic")
I("Put the oil filter in the box, then put the other filter on the shelf.",
  put(O("oil filter"), in_(O("box"))), put(O("filter", other=True), on(O("shelf"))),
  scene=S(o("oil-filter_1", 0.4, 0.2, size=(0.09, 0.09, 0.1)), o("air-filter_1", 0.4, -0.1, size=(0.12, 0.12, 0.05)),
          o("box_1", 0.7, 0.3, size=(0.2, 0.2, 0.15), receptacle=True),
          o("shelf_1", 0.75, -0.3, size=(0.2, 0.4, 0.2), graspable=False, receptacle=True)),
  out=["oil-filter_1", "box_1", "air-filter_1", "shelf_1"],
  note="'the other filter' = a filter other than the oil filter: the air filter")

I("Take the jack stand on the left and put it next to the other jack stand.",
  put(O("jack stand"), nxt(O("jack stand", other=True)), af=["leftmost"]),
  scene=S(o("jack-stand_1", 0.45, 0.25, size=(0.12, 0.12, 0.2)), o("jack-stand_2", 0.45, -0.25, size=(0.12, 0.12, 0.2)),
          cam=False), out=["jack-stand_1", "jack-stand_2"],
  note="robot only: the left one is jack-stand_1; the other jack stand (the destination) is jack-stand_2")

sec(H, "other", "pharmacy")
I("The blue inhaler goes in the bag, the other one on the tray.",
  put(O("inhaler", "blue"), in_(O("bag"))), put(O("inhaler", other=True), on(O("tray"))),
  scene=S(o("inhaler_1", 0.4, 0.2, "blue", size=(0.04, 0.06, 0.1)), o("inhaler_2", 0.4, -0.1, "red", size=(0.04, 0.06, 0.1)),
          o("bag_1", 0.7, 0.3, "white", size=(0.25, 0.15, 0.2), receptacle=True), o("tray_1", 0.7, -0.3)),
  out=["inhaler_1", "bag_1", "inhaler_2", "tray_1"], note="'X goes in Y' = put; the other inhaler is the red one")

sec(H, "other", "classroom")
I("Robot, put the big ruler in the bin and the other one on my desk.",
  put(O("ruler", s="large"), in_(O("bin"))), put(O("ruler", other=True), on(O("desk"))),
  scene=S(o("ruler_1", 0.4, 0.2, size=(0.03, 0.3, 0.005), size_attr="large"),
          o("ruler_2", 0.4, -0.1, size=(0.03, 0.15, 0.005), size_attr="small"),
          o("bin_1", 0.7, 0.3, size=(0.25, 0.35, 0.25), receptacle=True),
          o("desk_1", 0.75, -0.3, size=(0.3, 0.4, 0.05), graspable=False, receptacle=True)),
  out=["ruler_1", "bin_1", "ruler_2", "desk_1"], note="'big' = large; 'the other one' = the other ruler")

sec(H, "other", "cafe-barista")
I("Grab the other pitcher.", pick(O("pitcher", other=True)),
  scene=S(o("pitcher_1", 0.5, 0.15, size=(0.1, 0.1, 0.15)), o("pitcher_2", 0.5, -0.15, size=(0.1, 0.1, 0.15))),
  out=["defer"], note="no earlier referent to contrast with: 'the other' of two pitchers is unknown")

sec(H, "other", "stage-crew")
I("Put the dagger on the table and the other dagger in the trunk.",
  put(O("dagger"), on(O("table"))), put(O("dagger", other=True), in_(O("trunk"))),
  scene=S(o("dagger_1", 0.4, 0.15, size=(0.25, 0.04, 0.02)), o("dagger_2", 0.4, -0.15, size=(0.25, 0.04, 0.02)),
          o("table_1", 0.8, 0.3, cat="table", size=(0.3, 0.3, 0.3), graspable=False),
          o("trunk_1", 0.8, -0.3, size=(0.35, 0.25, 0.2), graspable=False, receptacle=True)),
  out=["defer"], note="two identical daggers: 'the dagger' of the first step is ambiguous")

# --------------------------------------------------------------- self-corrections
sec(H, "correction", "hotel-housekeeping")
I("Grab the shampoo, sorry, the conditioner.", pick(O("conditioner")),
  scene=S(o("shampoo_1", 0.5, 0.15, size=(0.06, 0.06, 0.18)), o("conditioner_1", 0.5, -0.15, size=(0.06, 0.06, 0.18))),
  out=["conditioner_1"], note="the later phrase replaces the retracted one")

sec(H, "correction", "mechanic")
I("Pass me the ratchet, no, the breaker bar.", pick(O("breaker bar")),
  scene=S(o("ratchet_1", 0.5, 0.15, size=(0.22, 0.04, 0.03)), o("breaker-bar_1", 0.5, -0.15, size=(0.45, 0.04, 0.03))),
  out=["breaker-bar_1"], note="'no, the Y' corrects the ratchet to the breaker bar")

sec(H, "correction", "pharmacy")
I("Put the bottle on the left tray, I mean the right tray.", put(O("bottle"), on(O("tray")), daf=["rightmost"]),
  scene=S(o("bottle_1", 0.35, 0.0, size=(0.05, 0.05, 0.09)), o("tray_1", 0.65, 0.3), o("tray_2", 0.65, -0.3), cam=False),
  out=["bottle_1", "tray_2"], note="the corrected destination is the right tray; robot only: -y")
I("The bottle on my left, no, your left.", pick(O("bottle"), af=["leftmost"], cue="robot"),
  scene=S(*row("bottle", 3), user=True), out=["bottle_1"], note="the cue is corrected to the robot's; robot left = +y")

I("Grab the blue bottle, wait, no, the green one.", pick(O("bottle", "green")),
  scene=S(*row("bottle", 3, colors=["blue", "green", "white"])), out=["bottle_2"],
  note="'wait, no' marks the correction; 'one' = bottle")

sec(H, "correction", "classroom")
I("Bring me the red crayon, actually, make it the blue one.", pick(O("crayon", "blue")),
  scene=S(*row("crayon", 3, colors=["red", "blue", "green"], size=(0.09, 0.01, 0.01))), out=["crayon_2"],
  note="'actually, make it' marks the correction; 'one' takes the retracted phrase's noun")

sec(H, "correction", "cafe-barista")
I("grab the oat milk, uh, no, the almond milk", pick(O("almond milk")),
  scene=S(o("oat-milk_1", 0.5, 0.15, size=(0.07, 0.07, 0.2)), o("almond-milk_1", 0.5, -0.15, size=(0.07, 0.07, 0.2))),
  out=["almond-milk_1"], note="'uh' is a filler; the almond milk replaces the oat milk")

I("Can I get the oat milk, actually no, the whole milk, sorry.", pick(O("whole milk")),
  scene=S(o("oat-milk_1", 0.5, 0.25, size=(0.07, 0.07, 0.2)), o("whole-milk_1", 0.5, 0.0, size=(0.07, 0.07, 0.2)),
          o("almond-milk_1", 0.5, -0.25, size=(0.07, 0.07, 0.2))), out=["whole-milk_1"],
  note="'actually no' marks the correction; the whole milk replaces the oat milk")

sec(H, "correction", "stage-crew")
I("Take the second candle from the left, the third, sorry.", pick(O("candle"), af=[("leftmost", 3)]),
  scene=S(*row("candle", 4, size=(0.04, 0.04, 0.2)), cam=False), out=["candle_3"],
  note="the correction restates only the ordinal: the third candle from the left; robot only")

# --------------------------------------------------------------- attributes
sec(H, "attribute", "hotel-housekeeping")
I("Grab the grey towel.", pick(O("towel", "grey")),
  scene=S(*row("towel", 4, colors=["white", "grey", "white", "white"], size=(0.2, 0.1, 0.04))), out=["towel_2"],
  note="one grey towel among four")
I("hand me the blue pillow", pick(O("pillow", "blue")),
  scene=S(*row("pillow", 3, colors=["blue", "white", "blue"], size=(0.15, 0.1, 0.06))), out=["defer"],
  note="two blue pillows")

sec(H, "attribute", "mechanic")
I("Pass me the yellow screwdriver.", pick(O("screwdriver", "yellow")),
  scene=S(*row("screwdriver", 2, colors=["red", "black"], size=(0.2, 0.03, 0.03))), out=["defer"],
  note="no screwdriver is yellow: missing-target, not the nearest fit")

sec(H, "attribute", "pharmacy")
I("Take the small bottle.", pick(O("bottle", s="small")),
  scene=S(o("bottle_1", 0.5, 0.2, size=(0.08, 0.08, 0.2), size_attr="large"),
          o("bottle_2", 0.5, 0.0, size=(0.04, 0.04, 0.08), size_attr="small"),
          o("bottle_3", 0.5, -0.2, size=(0.08, 0.08, 0.2), size_attr="large")), out=["bottle_2"],
  note="one small bottle (its detector size word and its box agree)")
I("Grab the vial on the blue tray.", pick(O("vial"), on(O("tray", "blue"))),
  scene=S(o("tray_1", 0.5, 0.2, "white"), o("tray_2", 0.5, -0.2, "blue"),
          o("vial_1", 0.5, 0.2, size=(0.02, 0.02, 0.05), z=0.055), o("vial_2", 0.5, -0.2, size=(0.02, 0.02, 0.05), z=0.055)),
  out=["vial_2"], note="the anchor's colour is enforced: vial_2 stands on the blue tray")

sec(H, "attribute", "classroom")
I("Hand me the metal ruler.", pick(O("ruler", m="metal")),
  scene=S(o("ruler_1", 0.5, 0.25, size=(0.03, 0.15, 0.005), material="plastic"),
          o("ruler_2", 0.5, 0.0, size=(0.03, 0.15, 0.005), material="metal"),
          o("ruler_3", 0.5, -0.25, size=(0.03, 0.15, 0.005), material="wood")), out=["ruler_2"],
  note="only ruler_2 is metal")

sec(H, "attribute", "cafe-barista")
I("Could you pass me the large white mug?", pick(O("mug", "white", "large")),
  scene=S(o("mug_1", 0.5, 0.2, "white", size=(0.07, 0.07, 0.08), size_attr="small"),
          o("mug_2", 0.5, 0.0, "white", size=(0.1, 0.1, 0.12), size_attr="large"),
          o("mug_3", 0.5, -0.2, "black", size=(0.1, 0.1, 0.12), size_attr="large")), out=["mug_2"],
  note="only mug_2 is both white and large")

sec(H, "attribute", "stage-crew")
I("Take the black top hat.", pick(O("top hat", "black")),
  scene=S(o("top-hat_1", 0.5, 0.15, "grey", size=(0.2, 0.2, 0.15)), o("top-hat_2", 0.5, -0.15, "black", size=(0.2, 0.2, 0.15))),
  out=["top-hat_2"], note="the colour picks one of two top hats")

# --------------------------------------------------------------- multi-word names
sec(H, "multiword", "cafe-barista")
I("Grab the vanilla syrup.", pick(O("vanilla syrup")),
  scene=S(o("vanilla-syrup_1", 0.5, 0.15, size=(0.07, 0.07, 0.25)), o("caramel-syrup_1", 0.5, -0.15, size=(0.07, 0.07, 0.25))),
  out=["vanilla-syrup_1"], note="the full name tells the two syrups apart")
I("pass me the syrup", pick(O("syrup")),
  scene=S(o("vanilla-syrup_1", 0.5, 0.15, size=(0.07, 0.07, 0.25)), o("caramel-syrup_1", 0.5, -0.15, size=(0.07, 0.07, 0.25))),
  out=["defer"], note="the head 'syrup' fits both labels")
I("Grab me a hot cup.", pick(O("hot cup")),
  scene=S(o("hot-cup_1", 0.5, 0.15, "white"), o("cold-cup_1", 0.5, -0.15, size=(0.09, 0.09, 0.14))),
  out=["hot-cup_1"], note="'hot cup' is a product type, not an attribute")

sec(H, "multiword", "mechanic")
I("Hand me the oil filter.", pick(O("oil filter")),
  scene=S(o("oil-filter_1", 0.5, 0.15, size=(0.09, 0.09, 0.1)), o("air-filter_1", 0.5, -0.15, size=(0.12, 0.12, 0.05))),
  out=["oil-filter_1"], note="oil filter against air filter")
I("Grab the wrench.", pick(O("wrench")),
  scene=S(o("torque-wrench_1", 0.5, 0.2, size=(0.3, 0.04, 0.03)), o("socket-wrench_1", 0.5, -0.15, size=(0.25, 0.04, 0.03))),
  out=["defer"], note="'wrench' is the head of both labels")

sec(H, "multiword", "pharmacy")
I("Grab the nasal spray.", pick(O("nasal spray")),
  scene=S(o("nasal-spray_1", 0.5, 0.15, size=(0.04, 0.04, 0.12)), o("throat-spray_1", 0.5, -0.15, size=(0.04, 0.04, 0.12))),
  out=["nasal-spray_1"], note="two sprays told apart by the name's modifier")

sec(H, "multiword", "hotel-housekeeping")
I("Pass me the body lotion.", pick(O("body lotion")),
  scene=S(o("hand-lotion_1", 0.5, 0.15, size=(0.05, 0.05, 0.15)), o("body-lotion_1", 0.5, -0.15, size=(0.06, 0.06, 0.18))),
  out=["body-lotion_1"], note="body lotion against hand lotion")

sec(H, "multiword", "classroom")
I("Can somebody pass me the glue stick?", pick(O("glue stick")),
  scene=S(o("glue-bottle_1", 0.5, 0.15, size=(0.05, 0.05, 0.12)), o("glue-stick_1", 0.5, -0.15, size=(0.03, 0.03, 0.1))),
  out=["glue-stick_1"], note="a request to the room is a request to the robot; glue stick against glue bottle")

sec(H, "multiword", "stage-crew")
I("Take the magic wand.", pick(O("magic wand")),
  scene=S(o("walking-stick_1", 0.5, 0.15, size=(0.8, 0.03, 0.03)), o("magic-wand_1", 0.5, -0.15, size=(0.35, 0.02, 0.02))),
  out=["magic-wand_1"], note="one magic wand")

# --------------------------------------------------------------- parts
sec(H, "part", "mechanic")
I("Put the ratchet in the top drawer of the tool chest.",
  put(O("ratchet"), in_(O("drawer", part="top drawer", of=O("tool chest")))),
  scene=S(o("ratchet_1", 0.35, -0.2, size=(0.22, 0.04, 0.03)),
          o("tool-chest_1", 0.65, 0.25, "red", size=(0.3, 0.4, 0.45), graspable=False),
          o("drawer_top", 0.65, 0.25, cat="drawer", size=(0.28, 0.36, 0.1), z=0.38, part_of="tool-chest_1",
            part="top drawer", graspable=False, receptacle=True),
          o("drawer_bottom", 0.65, 0.25, cat="drawer", size=(0.28, 0.36, 0.1), z=0.08, part_of="tool-chest_1",
            part="bottom drawer", graspable=False, receptacle=True)),
  out=["ratchet_1", "drawer_top"], note="the chest declares a top and a bottom drawer")

sec(H, "part", "hotel-housekeeping")
I("Put the soap on the top shelf of the cart.", put(O("soap"), on(O("shelf", part="top shelf", of=O("cart")))),
  scene=S(o("soap_1", 0.35, -0.2, size=(0.08, 0.05, 0.03)),
          o("cart_1", 0.7, 0.2, size=(0.4, 0.3, 0.5), graspable=False),
          o("shelf_top", 0.7, 0.2, cat="shelf", size=(0.4, 0.3, 0.02), z=0.45, part_of="cart_1", part="top shelf",
            graspable=False, receptacle=True),
          o("shelf_bottom", 0.7, 0.2, cat="shelf", size=(0.4, 0.3, 0.02), z=0.1, part_of="cart_1", part="bottom shelf",
            graspable=False, receptacle=True)),
  out=["soap_1", "shelf_top"], note="the cart declares two shelves")
I("Grab the soap from the top shelf of the cart.", pick(O("soap"), on(O("shelf", part="top shelf", of=O("cart")))),
  scene=S(o("cart_1", 0.6, 0.0, size=(0.4, 0.3, 0.5), graspable=False),
          o("shelf_top", 0.6, 0.0, cat="shelf", size=(0.4, 0.3, 0.02), z=0.45, part_of="cart_1", part="top shelf",
            graspable=False, receptacle=True),
          o("shelf_bottom", 0.6, 0.0, cat="shelf", size=(0.4, 0.3, 0.02), z=0.1, part_of="cart_1", part="bottom shelf",
            graspable=False, receptacle=True),
          o("soap_1", 0.6, 0.08, size=(0.08, 0.05, 0.03), z=0.475), o("soap_2", 0.6, -0.08, size=(0.08, 0.05, 0.03), z=0.125)),
  out=["soap_1"], note="'from' a support = on; soap_1 lies on the top shelf, soap_2 on the bottom one")

sec(H, "part", "pharmacy")
I("Drop the capsule in the Monday compartment.", put(O("capsule"), in_(O("compartment", part="monday compartment"))),
  scene=S(o("capsule_1", 0.35, -0.2, "white", size=(0.02, 0.01, 0.01)),
          o("pill-organizer_1", 0.6, 0.2, size=(0.06, 0.3, 0.03), graspable=False),
          o("compartment_mon", 0.6, 0.32, cat="compartment", size=(0.05, 0.05, 0.03), part_of="pill-organizer_1",
            part="monday compartment", graspable=False, receptacle=True),
          o("compartment_tue", 0.6, 0.26, cat="compartment", size=(0.05, 0.05, 0.03), part_of="pill-organizer_1",
            part="tuesday compartment", graspable=False, receptacle=True)),
  out=["capsule_1", "compartment_mon"], note="'drop X in Y' = put; the part named without its parent")

sec(H, "part", "classroom")
I("Put the chalk in the left drawer of the desk.", put(O("chalk"), in_(O("drawer", part="left drawer", of=O("desk")))),
  scene=S(o("chalk_1", 0.35, 0.0, "white", size=(0.08, 0.015, 0.015)),
          o("desk_1", 0.7, 0.0, size=(0.4, 0.8, 0.3), graspable=False),
          o("drawer_l", 0.7, 0.2, cat="drawer", size=(0.35, 0.3, 0.08), z=0.2, part_of="desk_1", part="left drawer",
            graspable=False, receptacle=True),
          o("drawer_r", 0.7, -0.2, cat="drawer", size=(0.35, 0.3, 0.08), z=0.2, part_of="desk_1", part="right drawer",
            graspable=False, receptacle=True)),
  out=["chalk_1", "drawer_l"], note="'left drawer' is the part's name on the desk, not a frame word")

sec(H, "part", "cafe-barista")
I("Put the lid in the back compartment of the caddy.",
  put(O("lid"), in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("lid_1", 0.35, -0.2, size=(0.09, 0.09, 0.01)),
          o("caddy_1", 0.6, 0.2, size=(0.3, 0.15, 0.1), graspable=False),
          o("compartment_front", 0.55, 0.2, cat="compartment", size=(0.12, 0.14, 0.08), part_of="caddy_1",
            part="front compartment", graspable=False, receptacle=True),
          o("compartment_back", 0.68, 0.2, cat="compartment", size=(0.12, 0.14, 0.08), part_of="caddy_1",
            part="back compartment", graspable=False, receptacle=True)),
  out=["lid_1", "compartment_back"], note="the caddy declares a front and a back compartment")

sec(H, "part", "stage-crew")
I("Put the crown in the bottom drawer of the cabinet.",
  put(O("crown"), in_(O("drawer", part="bottom drawer", of=O("cabinet")))),
  scene=S(o("crown_1", 0.35, -0.2, "gold", size=(0.15, 0.15, 0.1)),
          o("cabinet_1", 0.65, 0.25, size=(0.3, 0.4, 0.45), graspable=False),
          o("drawer_top", 0.65, 0.25, cat="drawer", size=(0.28, 0.36, 0.12), z=0.38, part_of="cabinet_1",
            part="top drawer", graspable=False, receptacle=True),
          o("drawer_middle", 0.65, 0.25, cat="drawer", size=(0.28, 0.36, 0.12), z=0.22, part_of="cabinet_1",
            part="middle drawer", graspable=False, receptacle=True)),
  out=["crown_1", "defer"], note="the cabinet declares no bottom drawer: the place aborts (missing-anchor)")
