"""Heldout3 split (session 4, untouched), part C: parts, multi-word names, attributes,
unparsed modifiers, unsupported verbs, plain requests, and weighted extra positional /
negation items. Conventions as in items_heldout3_a.py's docstring."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

desk = [o("desk_1", 0.6, -0.2, size=(0.4, 0.3, 0.4), graspable=False),
        o("drawer_1", 0.6, -0.2, part="top drawer", part_of="desk_1", z=0.33, graspable=False, receptacle=True),
        o("drawer_2", 0.6, -0.2, part="bottom drawer", part_of="desk_1", z=0.1, graspable=False, receptacle=True)]

# --------------------------------------------------------------- parts
sec(H, "part", "office")
I("put the stapler in the top drawer of the desk",
  put(O("stapler"), in_(O("drawer", part="top drawer", of=O("desk")))),
  scene=S(o("stapler_1", 0.35, 0.2), *desk), out=["stapler_1", "drawer_1"], note="the desk's top drawer is drawer_1")
I("drop the tape in the bottom drawer", put(O("tape"), in_(O("drawer", part="bottom drawer"))),
  scene=S(o("tape_1", 0.35, 0.2), *desk), out=["tape_1", "drawer_2"], note="bottom drawer = drawer_2")
I("put the pen in the drawer", put(O("pen"), in_(O("drawer"))),
  scene=S(o("pen_1", 0.35, 0.2, size=(0.14, 0.01, 0.01)), *desk), out=["pen_1", "defer"],
  note="two drawers and no part named: the destination is ambiguous")

sec(H, "part", "recipe")
stove = [o("stove_1", 0.6, 0.0, graspable=False),
         o("burner_1", 0.5, 0.1, part="front left burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
         o("burner_2", 0.7, -0.1, part="back right burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)]
I("next up, the saucepan goes on the back right burner",
  put(O("saucepan"), on(O("burner", part="back right burner"))),
  scene=S(o("saucepan_1", 0.35, 0.3, size=(0.18, 0.18, 0.1)), *stove), out=["saucepan_1", "burner_2"],
  note="'next up,' is a narration frame; the back right burner is burner_2")
I("and we put the kettle on the front left burner of the stove",
  put(O("kettle"), on(O("burner", part="front left burner", of=O("stove")))),
  scene=S(o("kettle_1", 0.35, -0.3), *stove), out=["kettle_1", "burner_1"], note="burner_1 is the front left one")

sec(H, "part", "craft-table")
organiser = [o("organizer_1", 0.6, 0.0, size=(0.3, 0.15, 0.08), graspable=False),
             o("compartment_1", 0.6, 0.1, part="left compartment", part_of="organizer_1", z=0.04, graspable=False, receptacle=True),
             o("compartment_2", 0.6, -0.1, part="right compartment", part_of="organizer_1", z=0.04, graspable=False, receptacle=True)]
I("put the bead in the left compartment of the organizer",
  put(O("bead"), in_(O("compartment", part="left compartment", of=O("organizer")))),
  scene=S(o("bead_1", 0.35, 0.2, size=(0.02, 0.02, 0.02)), *organiser), out=["bead_1", "compartment_1"],
  note="the named part, not a frame rank: compartment_1 carries the part label")

sec(H, "part", "museum")
I("Place the brooch in the top tray of the cabinet.",
  put(O("brooch"), in_(O("tray", part="top tray", of=O("cabinet")))),
  note="a cabinet's tray named as a part")

sec(H, "part", "gardener")
I("put the trowel on the bottom shelf of the rack",
  put(O("trowel"), on(O("shelf", part="bottom shelf", of=O("rack")))),
  scene=S(o("trowel_1", 0.35, 0.2, size=(0.25, 0.06, 0.03)), o("rack_1", 0.65, -0.2, size=(0.4, 0.2, 0.5), graspable=False, receptacle=False),
          o("shelf_1", 0.65, -0.2, part="top shelf", part_of="rack_1", z=0.45, graspable=False, receptacle=True),
          o("shelf_2", 0.65, -0.2, part="bottom shelf", part_of="rack_1", z=0.1, graspable=False, receptacle=True)),
  out=["trowel_1", "shelf_2"], note="bottom shelf = shelf_2")

# --------------------------------------------------------------- multiword
sec(H, "multiword", "craft-table")
I("hand me the glue gun", pick(O("glue gun")),
  scene=S(o("glue-gun_1", 0.45, 0.15), o("glue-stick_1", 0.45, -0.15, size=(0.03, 0.03, 0.1))), out=["glue-gun_1"],
  note="'glue gun' is one name; the glue stick is another object")
I("take the pipe cleaner", pick(O("pipe cleaner")),
  scene=S(o("pipe-cleaner_1", 0.45, 0.15, size=(0.2, 0.01, 0.01)), o("pipe_1", 0.45, -0.15)), out=["pipe-cleaner_1"],
  note="a pipe cleaner is not a pipe")

sec(H, "multiword", "office")
I("grab the paper clip box", pick(O("paper clip box")),
  scene=S(o("paper-clip-box_1", 0.45, 0.15, size=(0.08, 0.05, 0.03)), o("box_1", 0.45, -0.15)), out=["paper-clip-box_1"],
  note="the whole name matches one object; the plain box is a head-noun match only")
I("hand me the sticky notes", pick(O("sticky note", n="all")),
  note="a bare plural = all")
I("take the coffee mug", pick(O("coffee mug")),
  scene=S(o("coffee-mug_1", 0.45, 0.2), o("tea-mug_1", 0.45, -0.2, cat="tea mug")), out=["coffee-mug_1"],
  note="the modifier is part of the name: the tea mug does not fit")

sec(H, "multiword", "recipe")
I("now we grab the olive oil", pick(O("olive oil")),
  scene=S(o("olive-oil_1", 0.45, 0.2, size=(0.07, 0.07, 0.25)), o("sesame-oil_1", 0.45, -0.2, size=(0.06, 0.06, 0.2))),
  out=["olive-oil_1"], note="two oils: the full name picks olive oil")
I("take the oil", pick(O("oil")),
  scene=S(o("olive-oil_1", 0.45, 0.2, size=(0.07, 0.07, 0.25)), o("sesame-oil_1", 0.45, -0.2, size=(0.06, 0.06, 0.2))),
  out=["defer"], note="the head noun 'oil' fits both oils: ask which")
I("pop the soy sauce next to the rice cooker", put(O("soy sauce"), nxt(O("rice cooker"))),
  note="two multi-word names; next_to gives placeable")

sec(H, "multiword", "retail-shelf")
I("pull the peanut butter jar", pick(O("peanut butter jar")),
  scene=S(o("peanut-butter-jar_1", 0.45, 0.2), o("butter_1", 0.45, -0.2)), out=["peanut-butter-jar_1"],
  note="peanut butter is not butter")
I("grab the dish soap", pick(O("dish soap")),
  scene=S(o("dish-soap_1", 0.45, 0.2, size=(0.07, 0.05, 0.2)), o("hand-soap_1", 0.45, -0.2, size=(0.07, 0.05, 0.18))),
  out=["dish-soap_1"], note="the hand soap is another soap")

sec(H, "multiword", "toddler-parent")
I("give him the sippy cup", pick(O("sippy cup")),
  scene=S(o("sippy-cup_1", 0.45, 0.2), o("cup_1", 0.45, -0.2)), out=["sippy-cup_1"], note="a sippy cup, not the plain cup")

# --------------------------------------------------------------- attributes
sec(H, "attribute", "craft-table")
I("pass me the yellow ribbon", pick(O("ribbon", "yellow")),
  scene=S(*row("ribbon", 5, dy=-0.12, colors=["red", "blue", "yellow", "green", "red"], size=(0.1, 0.03, 0.01))),
  out=["ribbon_3"], note="one yellow ribbon among five: a clear colour decides")
I("grab the purple bead", pick(O("bead", "purple")),
  scene=S(o("bead_1", 0.45, 0.1, "purple", size=(0.02, 0.02, 0.02)), o("bead_2", 0.45, -0.1, "purple", size=(0.02, 0.02, 0.02)),
          o("bead_3", 0.5, 0.0, "white", size=(0.02, 0.02, 0.02))), out=["defer"], note="two purple beads: ambiguous between those two")
I("take the wooden ruler", pick(O("ruler", m="wood")),
  scene=S(o("ruler_1", 0.45, 0.15, material="metal", size=(0.3, 0.03, 0.005)), o("ruler_2", 0.45, -0.15, material="wood", size=(0.3, 0.03, 0.005))),
  out=["ruler_2"], note="'wooden' = material wood")

sec(H, "attribute", "office")
I("grab the black mug", pick(O("mug", "black")),
  scene=S(o("mug_1", 0.45, 0.15, "white"), o("mug_2", 0.45, -0.15, "blue")), out=["defer"],
  note="no black mug: missing target, ask about the others")
I("hand me the small notebook", pick(O("notebook", s="small")),
  scene=S(o("notebook_1", 0.45, 0.15, size_attr="large"), o("notebook_2", 0.45, -0.15, size_attr="small")),
  out=["notebook_2"], note="the detector's size words decide")

sec(H, "attribute", "gardener")
I("take the green watering can", pick(O("watering can", "green")),
  scene=S(o("watering-can_1", 0.45, 0.2, "green", size=(0.2, 0.1, 0.2)), o("watering-can_2", 0.45, -0.2, "red", size=(0.2, 0.1, 0.2))),
  out=["watering-can_1"], note="one green can")
I("grab the plastic pot", pick(O("pot", m="plastic")),
  scene=S(o("pot_1", 0.45, 0.2, material="terracotta"), o("pot_2", 0.45, -0.2, material="plastic")), out=["pot_2"],
  note="material decides")

sec(H, "attribute", "game-stream")
I("grab the gold coin lets go", pick(O("coin", "gold")),
  scene=S(o("coin_1", 0.45, 0.15, "gold", size=(0.03, 0.03, 0.005)), o("coin_2", 0.45, -0.15, "silver", size=(0.03, 0.03, 0.005))),
  out=["coin_1"], note="one gold coin")

sec(H, "attribute", "museum")
I("Lift the glass vase.", pick(O("vase", m="glass")),
  scene=S(o("vase_1", 0.45, 0.2, material="ceramic"), o("vase_2", 0.45, -0.2, material="glass")), out=["vase_2"],
  note="material glass")

# --------------------------------------------------------------- unparsed
sec(H, "unparsed", "surgeon-assistant")
I("Forceps, the curved ones.", pick(O("forceps"), un=["curved"]),
  scene=S(o("forceps_1", 0.45, 0.15), o("forceps_2", 0.45, -0.15)), out=["defer"],
  note="'curved' (shape) has no slot: unparsed words never execute")
I("Scalpel, handle toward me.", pick(O("scalpel"), un=["handle toward me"]),
  scene=S(o("scalpel_1", 0.45, 0.0, size=(0.15, 0.02, 0.01))), out=["defer"], note="an orientation request is reported")

sec(H, "unparsed", "museum")
I("Take the vase with both hands.", pick(O("vase"), un=["both hands"]),
  scene=S(o("vase_1", 0.45, 0.0)), out=["defer"], note="a grasp manner the program cannot carry is reported")
I("Move the jug with the chipped spout to the tray.", put(O("jug"), on(O("tray")), un=["chipped spout"]),
  scene=S(o("jug_1", 0.4, 0.2), o("jug_2", 0.4, -0.1), o("tray_1", 0.7, 0.0)), out=["defer"],
  note="'with the chipped spout' (a part's condition) has no slot")

sec(H, "unparsed", "gardener")
I("grab the pot with the basil in it", pick(O("pot"), un=["basil in it"]),
  scene=S(o("pot_1", 0.45, 0.2), o("pot_2", 0.45, -0.2)), out=["defer"], note="contents are reported")
I("take the hose that's all tangled", pick(O("hose"), un=["all tangled"]),
  scene=S(o("hose_1", 0.45, 0.0, size=(0.2, 0.2, 0.08))), out=["defer"], note="a condition with no key is reported")

sec(H, "unparsed", "office")
I("grab the mug I left by the printer this morning", pick(O("mug"), near(O("printer")), un=["left", "morning"]),
  note="'I left' and the time phrase have no slot")
I("take the folder with the coffee stain", pick(O("folder"), un=["coffee stain"]),
  scene=S(o("folder_1", 0.45, 0.2), o("folder_2", 0.45, -0.2)), out=["defer"], note="a stain is no attribute")

sec(H, "unparsed", "retail-shelf")
I("pull the cereal box that's past its date", pick(O("cereal box"), un=["past its date"]),
  scene=S(o("cereal-box_1", 0.45, 0.0, size=(0.1, 0.06, 0.25))), out=["defer"], note="expiry is no attribute: reported")

sec(H, "unparsed", "toddler-parent")
I("give her the cup with the duck on it", pick(O("cup"), un=["duck on it"]),
  scene=S(o("cup_1", 0.45, 0.2), o("cup_2", 0.45, -0.2), o("duck_1", 0.6, 0.3, size=(0.08, 0.06, 0.07))),
  out=["defer"], note="a printed picture is a pattern, reported; the toy duck in the scene is not 'on' a cup")

sec(H, "verb-unsupported", "recipe")
I("now we crack the egg into the bowl", err=True, note="cracking is not a pick/place action")
I("and then we just stir the sauce", err=True)
sec(H, "verb-unsupported", "office")
I("open the top drawer and put the tape in it", err=True, note="the place depends on the unsupported open")
I("put the mug on the coaster and turn off the lamp", put(O("mug"), on(O("coaster"))), top=["turn off the lamp"],
  scene=S(o("mug_1", 0.4, 0.2), o("coaster_1", 0.65, -0.2, size=(0.1, 0.1, 0.005), receptacle=True), o("lamp_1", 0.7, 0.3)),
  out=["mug_1", "coaster_1"], note="the put does not depend on the lamp: it executes; the unsupported clause is a top-level span")
sec(H, "verb-unsupported", "gardener")
I("water the seedlings", err=True)

# --------------------------------------------------------------- plain
sec(H, "plain", "office")
I("hand me the stapler", pick(O("stapler")),
  scene=S(o("stapler_1", 0.45, 0.1), o("tape_1", 0.45, -0.1)), out=["stapler_1"], note="one stapler")
I("set my mug down on the coaster", put(O("mug"), on(O("coaster"))),
  scene=S(o("mug_1", 0.4, 0.2), o("coaster_1", 0.65, -0.2, size=(0.1, 0.1, 0.005), receptacle=True)),
  out=["mug_1", "coaster_1"], note="unique mug, unique coaster; 'my' is a possessive determiner, 'set ... down on' = put on")
sec(H, "plain", "gardener")
I("move the pot onto the tray", put(O("pot"), on(O("tray"))),
  scene=S(o("pot_1", 0.4, 0.2), o("tray_1", 0.65, -0.2)), out=["pot_1", "tray_1"], note="plain put")
I("take the shears", pick(O("shears")),
  scene=S(o("trowel_1", 0.45, 0.15, size=(0.25, 0.06, 0.03))), out=["defer"], note="no shears in the scene: missing target")
sec(H, "plain", "radio-protocol")
I("Arm one, pick up the valve, over", pick(O("valve")),
  scene=S(o("valve_1", 0.45, 0.0)), out=["valve_1"], note="procedure words consumed; one valve")
I("Base to arm two, place the sample in the container, out", put(O("sample"), in_(O("container"))),
  scene=S(o("sample_1", 0.4, 0.2, size=(0.03, 0.03, 0.06)), o("container_1", 0.65, -0.2, receptacle=True)),
  out=["sample_1", "container_1"], note="call signs and 'out' consumed")
sec(H, "plain", "game-stream")
I("gg grab the crown", pick(O("crown")),
  scene=S(o("crown_1", 0.45, 0.0)), out=["crown_1"], note="one crown")
sec(H, "plain", "toddler-parent")
I("can you pass me the bottle for the baby", pick(O("bottle")), note="'for the baby' is a benefactive")
sec(H, "plain", "surgeon-assistant")
I("Suture.", pick(O("suture")), scene=S(o("suture_1", 0.45, 0.0, size=(0.05, 0.05, 0.01))), out=["suture_1"],
  note="a bare instrument call = pick")
sec(H, "plain", "museum")
I("Kindly place the figurine on the plinth.", put(O("figurine"), on(O("plinth"))),
  scene=S(o("figurine_1", 0.4, 0.2), o("plinth_1", 0.65, -0.2, size=(0.2, 0.2, 0.15), receptacle=True, graspable=False)),
  out=["figurine_1", "plinth_1"], note="plain put with politeness")
