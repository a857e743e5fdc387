"""Heldout5 split (session 5, untouched), part C (author F6, ids 001-099): multi-word
names, attributes, unparsed modifiers, unsupported verbs and plain everyday requests.
Voices and conventions: see items_heldout5_a.py's docstring.
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout5"

RING = (0.025, 0.025, 0.01)
BEAD = (0.014, 0.014, 0.014)
SCREW = (0.025, 0.008, 0.008)
LOAF = (0.22, 0.11, 0.09)
STEM = (0.45, 0.02, 0.02)
TOY = (0.08, 0.08, 0.06)
PBOWL = (0.15, 0.15, 0.06)
BUCKET = (0.22, 0.22, 0.28)
JAR = (0.09, 0.09, 0.12)
TRAY = (0.3, 0.22, 0.02)
VASE = (0.12, 0.12, 0.3)
MUG = (0.09, 0.09, 0.1)
SHELF = (0.25, 0.6, 0.02)

# --------------------------------------------------------------- multi-word names
sec(H, "multiword", "jeweller")
I("hand me the ring mandrel", pick(O("ring mandrel")),
  scene=S(o("ring-mandrel_1", 0.45, 0.1, size=(0.25, 0.03, 0.03)), o("ring_1", 0.45, -0.15, size=RING)),
  out=["ring-mandrel_1"], note="a ring mandrel is no ring: the compound name is the category")

sec(H, "multiword", "electronics-repair")
I("grab the desoldering pump will ya", pick(O("desoldering pump")),
  scene=S(o("desoldering-pump_1", 0.45, 0.2, size=(0.2, 0.03, 0.03)), o("soldering-iron_1", 0.45, -0.15, size=(0.22, 0.03, 0.03))),
  out=["desoldering-pump_1"], note="'will ya' is politeness")

sec(H, "multiword", "florist")
I("put the floral foam in the bucket", put(O("floral foam"), in_(O("bucket"))),
  scene=S(o("floral-foam_1", 0.35, 0.1, size=(0.2, 0.1, 0.08)), o("bucket_1", 0.65, -0.2, size=BUCKET)),
  out=["floral-foam_1", "bucket_1"], note="the brick's smaller side 0.10 fits the bucket's 0.22")

sec(H, "multiword", "bakery")
I("put the tin of shortbread on the shelf", put(O("shortbread tin"), on(O("shelf"))),
  scene=S(o("shortbread-tin_1", 0.35, 0.2, size=(0.15, 0.15, 0.08)), o("tin_1", 0.35, -0.1, size=(0.15, 0.15, 0.08)),
          o("shelf_1", 0.7, 0.0, size=SHELF, z=0.3)),
  out=["shortbread-tin_1", "shelf_1"],
  note="'a <vessel> of <contents>' = the vessel named by its contents (README, session 5)")

sec(H, "multiword", "pet-shop")
I("grab the bag of treats", pick(O("treat bag")),
  scene=S(o("treat-bag_1", 0.45, 0.15, size=(0.12, 0.06, 0.18)), o("bag_1", 0.45, -0.15, size=(0.2, 0.1, 0.25))),
  out=["treat-bag_1"], note="vessel named by its contents, singular head: treat bag")
I("can you put the food bowl on the mat", put(O("food bowl"), on(O("mat"))),
  scene=S(o("food-bowl_1", 0.35, 0.2, size=PBOWL), o("water-bowl_1", 0.35, -0.05, size=PBOWL),
          o("mat_1", 0.7, -0.1, size=(0.3, 0.4, 0.005), receptacle=True)),
  out=["food-bowl_1", "mat_1"], note="food bowl vs water bowl: the compound names tell them apart")

# --------------------------------------------------------------- attributes
sec(H, "attribute", "pet-shop")
I("put the rubber duck in the basket", put(O("duck", m="rubber"), in_(O("basket"))),
  scene=S(o("duck_1", 0.35, 0.15, material="rubber", size=TOY), o("duck_2", 0.35, -0.05, material="plastic", size=TOY),
          o("basket_1", 0.65, -0.2)),
  out=["duck_1", "basket_1"], note="rubber is a material")

sec(H, "attribute", "jeweller")
I("just the glass bead", pick(O("bead", m="glass")),
  scene=S(o("bead_1", 0.5, 0.1, material="wood", size=BEAD), o("bead_2", 0.5, -0.05, material="glass", size=BEAD)),
  out=["bead_2"], note="bare phrase = pick; 'just' is a filler")

sec(H, "attribute", "florist")
I("bring over the big vase", pick(O("vase", s="large")),
  scene=S(o("vase_1", 0.5, 0.2, size=(0.16, 0.16, 0.4), size_attr="large"),
          o("vase_2", 0.5, -0.15, size=(0.1, 0.1, 0.2), size_attr="small")),
  out=["vase_1"], note="big = large; 'bring over' = pick (handing)")

sec(H, "attribute", "bakery")
I("hand me the metal tin", pick(O("tin", m="metal")),
  scene=S(o("tin_1", 0.5, 0.2, material="ceramic", size=(0.13, 0.24, 0.08)),
          o("tin_2", 0.5, -0.15, material="metal", size=(0.13, 0.24, 0.08))),
  out=["tin_2"], note="material attribute")

sec(H, "attribute", "electronics-repair")
I("the little red screwdriver", pick(O("screwdriver", "red", "small")),
  scene=S(o("screwdriver_1", 0.5, 0.25, "red", size=(0.12, 0.02, 0.02), size_attr="small"),
          o("screwdriver_2", 0.5, 0.05, "red", size=(0.22, 0.03, 0.03), size_attr="large"),
          o("screwdriver_3", 0.5, -0.15, "yellow", size=(0.12, 0.02, 0.02), size_attr="small")),
  out=["screwdriver_1"], note="little = small; colour and size together single out screwdriver_1")

sec(H, "attribute", "blind-user")
I("the plastic cup please, not the glass one", pick(O("cup", m="plastic", ex=[X(m="glass")])),
  scene=S(o("cup_1", 0.5, 0.15, material="glass", size=(0.08, 0.08, 0.1)),
          o("cup_2", 0.5, -0.15, material="plastic", size=(0.08, 0.08, 0.1)), user=True),
  out=["cup_2"], note="a material the user can feel; the negated apposition is an exclusion")

# --------------------------------------------------------------- unparsed modifiers
sec(H, "unparsed", "jeweller")
I("the ring with the tiny scratch on it", pick(O("ring"), un=["tiny scratch on it"]),
  scene=S(o("ring_1", 0.5, 0.1, size=RING), o("ring_2", 0.5, -0.1, size=RING)), out=["defer"],
  note="a 'with' modifier the program cannot carry: span from its first content word to its last word")

sec(H, "unparsed", "electronics-repair")
I("grab the board with the burnt capacitor", pick(O("board"), un=["burnt capacitor"]),
  scene=S(o("board_1", 0.5, 0.15, size=(0.15, 0.1, 0.015)), o("board_2", 0.5, -0.15, size=(0.15, 0.1, 0.015))),
  out=["defer"], note="a part's condition: reported")

sec(H, "unparsed", "florist")
I("the rose that's starting to wilt", pick(O("rose"), un=["starting to wilt"]),
  scene=S(o("rose_1", 0.45, 0.1, "red", size=STEM), o("rose_2", 0.45, -0.1, "red", size=STEM)), out=["defer"],
  note="'that's' is a leading function word (README); the clause is reported")

sec(H, "unparsed", "bakery")
I("the loaf I took out first", pick(O("loaf"), un=["took out first"]),
  scene=S(o("bread_1", 0.45, 0.15, size=LOAF), o("bread_2", 0.45, -0.15, size=LOAF)), out=["defer"],
  note="what the speaker did earlier: reported from its first content word ('I' is a function word)")

sec(H, "unparsed", "pet-shop")
I("give me the toy that squeaks", pick(O("toy"), un=["squeaks"]),
  scene=S(o("toy_1", 0.5, 0.15, size=TOY), o("toy_2", 0.5, -0.15, size=TOY)), out=["defer"],
  note="a sound is no attribute key")

sec(H, "unparsed", "blind-user")
I("the mug I handed you before", pick(O("mug"), un=["handed you before"]),
  scene=S(o("mug_1", 0.5, 0.15, size=MUG), o("mug_2", 0.5, -0.15, size=MUG), user=True), out=["defer"],
  note="the history of the dialogue is not in the program")
I("the smooth one, not the bumpy one", pick(O("object"), un=["smooth", "bumpy"]),
  scene=S(o("stone_1", 0.5, 0.15, size=(0.05, 0.05, 0.03)), o("stone_2", 0.5, -0.15, size=(0.05, 0.05, 0.03)), user=True),
  out=["defer"], note="touch words have no attribute key; the negated one reports the modifier only")

# --------------------------------------------------------------- unsupported verbs
sec(H, "verb-unsupported", "florist")
I("trim the stems", err=True, note="cutting is no pick/place action")

sec(H, "verb-unsupported", "electronics-repair")
I("solder the red wire to the board", err=True, note="soldering is no pick/place action")

sec(H, "verb-unsupported", "bakery")
I("put the loaf in the bag and then slice the baguette", put(O("loaf"), in_(O("bag"))), top=["slice the baguette"],
  scene=S(o("bread_1", 0.35, 0.2, size=LOAF), o("baguette_1", 0.35, -0.1, size=(0.6, 0.07, 0.07)),
          o("bag_1", 0.7, 0.2, size=(0.3, 0.18, 0.05), receptacle=True)),
  out=["bread_1", "bag_1"],
  note="a trailing unsupported clause is a top-level span; the put before it does not depend on it and executes")

sec(H, "verb-unsupported", "pet-shop")
I("open the cage and put the hamster ball inside", err=True,
  note="the place depends on the unsupported open: the whole instruction is an error")

sec(H, "verb-unsupported", "jeweller")
I("polish up the gold ring for me", err=True, note="polishing is no pick/place action")

# --------------------------------------------------------------- plain
sec(H, "plain", "jeweller")
I("pop the pearl on the velvet pad", put(O("pearl"), on(O("pad", m="fabric"))),
  scene=S(o("pearl_1", 0.4, 0.1, "white", size=BEAD), o("pad_1", 0.6, -0.1, material="fabric", size=(0.15, 0.15, 0.01),
          receptacle=True)),
  out=["pearl_1", "pad_1"], note="velvet = fabric (lexicon material)")
I("can you hand me the loupe", pick(O("loupe")),
  scene=S(o("loupe_1", 0.45, 0.0, size=(0.04, 0.04, 0.03)), o("tweezers_1", 0.45, 0.25, size=(0.12, 0.01, 0.01))),
  out=["loupe_1"], note="question = the command")
I("put the silver chain in the small tray", put(O("chain", c="silver"), in_(O("tray", s="small"))),
  scene=S(o("chain_1", 0.35, 0.1, "silver", size=(0.06, 0.04, 0.01)),
          o("tray_1", 0.65, 0.2, size=(0.12, 0.09, 0.015), size_attr="small", receptacle=True),
          o("tray_2", 0.65, -0.2, size=(0.3, 0.22, 0.02), size_attr="large")),
  out=["chain_1", "tray_1"], note="the chain's 0.04 side fits the small tray's 0.09")
I("grab the pendant, the gold one", pick(O("pendant", c="gold")),
  scene=S(o("pendant_1", 0.5, 0.1, "silver", size=(0.03, 0.02, 0.005)), o("pendant_2", 0.5, -0.1, "gold", size=(0.03, 0.02, 0.005))),
  out=["pendant_2"], note="an apposition that adds a colour qualifies the same phrase")
I("the tweezers please", pick(O("tweezers")),
  scene=S(o("tweezers_1", 0.5, 0.0, size=(0.12, 0.01, 0.01))), out=["tweezers_1"],
  note="pluralia tantum: one object, no count; bare phrase = pick")
I("place the ring in the ring box, carefully", put(O("ring"), in_(O("ring box"))),
  scene=S(o("ring_1", 0.4, 0.1, size=RING), o("ring-box_1", 0.6, -0.1, size=(0.06, 0.06, 0.04), receptacle=True)),
  out=["ring_1", "ring-box_1"], note="a single manner word is consumed")

sec(H, "plain", "electronics-repair")
I("hand me the soldering iron", pick(O("soldering iron")),
  scene=S(o("soldering-iron_1", 0.5, 0.1, size=(0.22, 0.03, 0.03)), o("multimeter_1", 0.5, -0.2, size=(0.08, 0.15, 0.04))),
  out=["soldering-iron_1"], note="lexicon category")
I("put the screwdrvier back in the toolbox", put(O("screwdriver"), in_(O("toolbox"))),
  scene=S(o("screwdriver_1", 0.35, 0.15, size=(0.2, 0.03, 0.03)), o("toolbox_1", 0.65, -0.2, size=(0.4, 0.2, 0.15), receptacle=True)),
  out=["screwdriver_1", "toolbox_1"], note="typo corrected; 'back' consumed")
I("grab the blue wire", pick(O("wire", c="blue")),
  scene=S(o("wire_1", 0.5, 0.15, "blue", size=(0.2, 0.01, 0.01)), o("wire_2", 0.5, -0.1, "red", size=(0.2, 0.01, 0.01))),
  out=["wire_1"], note="colour tells the wires apart")
I("drop the fuse in the parts bin thx", put(O("fuse"), in_(O("parts bin"))),
  scene=S(o("fuse_1", 0.4, 0.1, size=(0.03, 0.006, 0.006)), o("parts-bin_1", 0.6, -0.15, size=(0.15, 0.1, 0.06), receptacle=True)),
  out=["fuse_1", "parts-bin_1"], note="'thx' is politeness")
I("pick the circuit board up off the mat", pick(O("circuit board"), on(O("mat"))),
  scene=S(o("mat_1", 0.55, 0.15, size=(0.3, 0.3, 0.005)), o("circuit-board_1", 0.55, 0.15, size=(0.15, 0.1, 0.015), z=0.0125),
          o("circuit-board_2", 0.45, -0.3, size=(0.15, 0.1, 0.015))),
  out=["circuit-board_1"], note="'pick X up off Y' = pick X on Y; circuit-board_2 lies on the bench")
I("ok so put the little battery on the shelf", put(O("battery", s="small"), on(O("shelf"))),
  scene=S(o("battery_1", 0.35, 0.2, size=(0.05, 0.015, 0.015), size_attr="small"),
          o("battery_2", 0.35, 0.0, size=(0.1, 0.05, 0.05), size_attr="large"), o("shelf_1", 0.7, -0.1, size=SHELF, z=0.3)),
  out=["battery_1", "shelf_1"],
  note="little = small; 'ok so' is a filler")

sec(H, "plain", "florist")
I("put the sunflowers in the bucket", pick(O("sunflower", n="all")), place(HELD, in_(O("bucket"))),
  scene=S(o("sunflower_1", 0.35, 0.2, "yellow", size=STEM), o("sunflower_2", 0.35, 0.05, "yellow", size=STEM),
          o("bucket_1", 0.7, -0.25, size=BUCKET)),
  out=[["sunflower_1", "sunflower_2"], "bucket_1", ["sunflower_1", "sunflower_2"], "bucket_1"],
  note="bare plural = all")
I("grab me the scissors", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.1), o("vase_1", 0.5, -0.2, size=VASE)), out=["scissors_1"], note="lexicon category")
I("the pink carnation, please", pick(O("carnation", c="pink")),
  scene=S(o("carnation_1", 0.45, 0.15, "pink", size=STEM), o("carnation_2", 0.45, -0.05, "white", size=STEM)),
  out=["carnation_1"], note="bare phrase = pick")
I("move the flowerpot onto the windowsill", put(O("flowerpot"), on(O("windowsill"))),
  scene=S(o("planter_1", 0.35, 0.0, size=(0.12, 0.12, 0.12)), o("windowsill_1", 0.75, 0.0, size=(0.15, 0.8, 0.02), z=0.2)),
  out=["planter_1", "windowsill_1"], note="flowerpot = planter (lexicon); the sill is 15 cm deep, the pot 12")
I("pop the peonies in teh vase", pick(O("peony", n="all")), place(HELD, in_(O("vase"))),
  scene=S(o("peony_1", 0.35, 0.2, "pink", size=STEM), o("peony_2", 0.35, 0.05, "pink", size=STEM),
          o("vase_1", 0.7, -0.25, size=VASE)),
  out=[["peony_1", "peony_2"], "vase_1", ["peony_1", "peony_2"], "vase_1"], note="typo 'teh'; bare plural = all")
I("put the twine on the shelf", put(O("twine"), on(O("shelf"))),
  note="a ball of twine; plain put")
I("could you pass me the green bucket", pick(O("bucket", c="green")),
  scene=S(o("bucket_1", 0.5, 0.25, "green", size=BUCKET), o("bucket_2", 0.5, -0.1, "gray", size=BUCKET)),
  out=["bucket_1"], note="question = the command")

sec(H, "plain", "bakery")
I("put the croissant on the plate", put(O("croissant"), on(O("plate"))),
  scene=S(o("croissant_1", 0.35, 0.15, size=(0.13, 0.07, 0.05)), o("plate_1", 0.65, -0.15)),
  out=["croissant_1", "plate_1"], note="plain put")
I("grab the rolling pin", pick(O("rolling pin")),
  scene=S(o("rolling-pin_1", 0.45, 0.1, size=(0.4, 0.05, 0.05)), o("bread_1", 0.45, -0.2, size=LOAF)),
  out=["rolling-pin_1"], note="compound name")
I("move the muffin tray onto the rack", put(O("muffin tray"), on(O("rack"))),
  scene=S(o("muffin-tray_1", 0.35, 0.2, size=(0.3, 0.2, 0.03)), o("rack_1", 0.7, -0.15, size=(0.35, 0.4, 0.04))),
  out=["muffin-tray_1", "rack_1"], note="the rack top holds the tray's footprint")
I("slide the loaf into the bag please", put(O("loaf"), in_(O("bag"))),
  scene=S(o("bread_1", 0.35, 0.15, size=LOAF), o("bag_1", 0.65, -0.2, size=(0.3, 0.18, 0.05), receptacle=True)),
  out=["bread_1", "bag_1"], note="loaf = bread; the loaf's 0.11 side fits the bag's 0.18")
I("pass me the tongs", pick(O("tongs")),
  scene=S(o("tongs_1", 0.5, 0.0, size=(0.25, 0.04, 0.03))), out=["tongs_1"], note="pluralia tantum: one object")
I("right, doughnut goes on the napkin", put(O("doughnut"), on(O("napkin"))),
  note="doughnut = donut (lexicon); 'right,' is a filler; 'X goes on Y' = put")
I("put the white loaf on the board thanks", put(O("loaf", c="white"), on(O("board"))),
  scene=S(o("bread_1", 0.35, 0.2, "white", size=LOAF), o("bread_2", 0.35, -0.05, "brown", size=LOAF),
          o("board_1", 0.7, -0.15, size=(0.35, 0.25, 0.02))),
  out=["bread_1", "board_1"], note="'thanks' is politeness")

sec(H, "plain", "pet-shop")
I("put the kibble scoop in the bin", put(O("kibble scoop"), in_(O("bin"))),
  scene=S(o("kibble-scoop_1", 0.35, 0.15, size=(0.15, 0.07, 0.05)), o("bin_1", 0.65, -0.2, size=(0.3, 0.3, 0.35), receptacle=True)),
  out=["kibble-scoop_1", "bin_1"], note="compound name")
I("give me the red leash", pick(O("leash", c="red")),
  scene=S(o("leash_1", 0.5, 0.15, "red", size=(0.15, 0.1, 0.03)), o("leash_2", 0.5, -0.15, "black", size=(0.15, 0.1, 0.03))),
  out=["leash_1"], note="colour")
I("move the brush to the shelf", put(O("brush"), on(O("shelf"))),
  scene=S(o("brush_1", 0.35, 0.1, size=(0.15, 0.05, 0.04)), o("shelf_1", 0.7, -0.1, size=SHELF, z=0.3)),
  out=["brush_1", "shelf_1"], note="'to Y' with a support = on")
I("hand me the collar mate", pick(O("collar")),
  scene=S(o("collar_1", 0.5, 0.0, size=(0.1, 0.1, 0.02)), o("leash_1", 0.5, 0.3, size=(0.15, 0.1, 0.03))),
  out=["collar_1"], note="'mate' is a vocative, consumed like politeness")
I("put the ball in the blue bowl", put(O("ball"), in_(O("bowl", c="blue"))),
  scene=S(o("ball_1", 0.35, 0.0, size=(0.06, 0.06, 0.06)), o("bowl_1", 0.65, 0.2, "blue", size=PBOWL),
          o("bowl_2", 0.65, -0.2, "yellow", size=PBOWL)),
  out=["ball_1", "bowl_1"], note="plain put with a colour on the destination")
I("can u take the chew toy out of the cage", pick(O("chew toy"), in_(O("cage"))),
  scene=S(o("cage_1", 0.6, 0.1, size=(0.4, 0.3, 0.25), receptacle=True),
          o("chew-toy_1", 0.6, 0.1, size=(0.09, 0.05, 0.05), z=0.03)),
  out=["chew-toy_1"], note="'u' = you; 'out of' a container = in")

sec(H, "plain", "blind-user")
I("pass me the mug please", pick(O("mug")),
  scene=S(o("mug_1", 0.45, 0.0, size=MUG), o("jar_1", 0.45, 0.3, size=JAR), user=True), out=["mug_1"],
  note="one mug")
I("could you put the mug down on the tray", put(O("mug"), on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.15, size=MUG), o("tray_1", 0.65, -0.15, size=TRAY), user=True),
  out=["mug_1", "tray_1"], note="'put X down on Y' = put")
I("please give me the jar", pick(O("jar")),
  scene=S(o("jar_1", 0.5, -0.1, size=JAR), o("cup_1", 0.5, 0.2, size=(0.08, 0.08, 0.1)), user=True),
  out=["jar_1"], note="plain pick")
I("can you put my phone in the basket", put(O("phone"), in_(O("basket"))),
  scene=S(o("phone_1", 0.35, 0.2, size=(0.15, 0.07, 0.01)), o("basket_1", 0.65, -0.2), user=True),
  out=["phone_1", "basket_1"],
  note="one phone: a possessive determiner ('my') with a unique referent restricts nothing and is consumed "
       "like 'the' (convention of this split)")
I("hand me the remote", pick(O("remote")),
  scene=S(o("remote_1", 0.5, 0.1, size=(0.15, 0.04, 0.02)), o("mug_1", 0.5, -0.2, size=MUG), user=True),
  out=["remote_1"], note="plain pick")
I("the kettle goes on the mat, cheers", put(O("kettle"), on(O("mat"))),
  scene=S(o("kettle_1", 0.35, 0.2, size=(0.18, 0.15, 0.22)), o("mat_1", 0.7, -0.2, size=(0.25, 0.25, 0.005), receptacle=True),
          user=True),
  out=["kettle_1", "mat_1"], note="'X goes on Y' = put; 'cheers' is politeness")
I("and now put the cup in the sink", put(O("cup"), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.1, size=(0.08, 0.08, 0.1)), o("sink_1", 0.65, -0.2, size=(0.4, 0.35, 0.2), receptacle=True),
          user=True),
  out=["cup_1", "sink_1"], note="'and now' is a filler")

# --------------------------------------------------------------- longer, run-on requests (part C classes)
sec(H, "plain", "jeweller")
I("ok can you lift the silver bracelet out of the display tray and set it on the counter mat",
  pick(O("bracelet", c="silver"), in_(O("display tray"))), place(HELD, on(O("counter mat"))),
  scene=S(o("display-tray_1", 0.55, 0.2, size=(0.3, 0.2, 0.03), receptacle=True),
          o("bracelet_1", 0.55, 0.25, "silver", size=(0.07, 0.07, 0.015), z=0.01),
          o("bracelet_2", 0.55, 0.13, "gold", size=(0.07, 0.07, 0.015), z=0.01),
          o("counter-mat_1", 0.45, -0.25, size=(0.25, 0.2, 0.005), receptacle=True)),
  out=["bracelet_1", "counter-mat_1"], note="'lift X out of Y' = pick X in Y; 'set it on Z' = place held")

sec(H, "plain", "electronics-repair")
I("pass the pliars", pick(O("pliers")),
  scene=S(o("pliers_1", 0.5, 0.1, size=(0.16, 0.05, 0.02)), o("screwdriver_1", 0.5, -0.2, size=(0.2, 0.03, 0.03))),
  out=["pliers_1"], note="typo corrected; pliers = one object")

sec(H, "plain", "pet-shop")
I("put teh squeaky bone in the bowel", put(O("squeaky bone"), in_(O("bowl"))),
  scene=S(o("squeaky-bone_1", 0.35, 0.1, size=(0.12, 0.04, 0.03)), o("bowl_1", 0.65, -0.15, size=PBOWL)),
  out=["squeaky-bone_1", "bowl_1"], note="two typos corrected ('teh', 'bowel'); 'squeaky bone' is a toy's name")

sec(H, "attribute", "florist")
I("ok next, the orange gerbera goes in the small vase on the left",
  put(O("gerbera", c="orange"), in_(O("vase", s="small")), daf=["leftmost"]),
  scene=S(o("gerbera_1", 0.35, 0.0, "orange", size=STEM), o("gerbera_2", 0.35, -0.15, "pink", size=STEM),
          o("vase_1", 0.75, 0.3, size=(0.1, 0.1, 0.18), size_attr="small"),
          o("vase_2", 0.75, 0.1, size=(0.15, 0.15, 0.4), size_attr="large"),
          o("vase_3", 0.75, -0.3, size=(0.1, 0.1, 0.18), size_attr="small"), cam=False),
  out=["gerbera_1", "vase_1"],
  note="'ok next,' is a filler; robot frame only: of the two small vases the left (+y) one is vase_1")

sec(H, "multiword", "bakery")
I("take the tray of scones out of the oven", pick(O("scone tray"), in_(O("oven"))),
  scene=S(o("oven_1", 0.65, 0.0, size=(0.45, 0.45, 0.35), z=0.175, graspable=False, receptacle=True),
          o("scone-tray_1", 0.65, 0.0, size=(0.3, 0.25, 0.03), z=0.05),
          o("tray_1", 0.35, 0.35, size=(0.3, 0.22, 0.02))),
  out=["scone-tray_1"], note="vessel named by its contents; 'out of' the oven (a container) = in")

sec(H, "unparsed", "pet-shop")
I("could you grab the little mouse toy from the basket on the left",
  pick(O("mouse toy", s="small"), in_(O("basket")), un=["left"]),
  scene=S(o("basket_1", 0.6, 0.25), o("basket_2", 0.6, -0.25),
          o("mouse-toy_1", 0.6, 0.25, size=(0.06, 0.03, 0.03), size_attr="small", z=0.03),
          o("mouse-toy_2", 0.6, -0.25, size=(0.06, 0.03, 0.03), size_attr="small", z=0.03)),
  out=["defer"], note="an anchor cannot carry an anchor-free constraint (README: 'the left plate'): 'left' reported")

sec(H, "unparsed", "blind-user")
I("the heavy one on my left", pick(O("object"), af=["leftmost"], cue="user", un=["heavy"]),
  scene=S(o("jar_1", 0.5, 0.2, size=JAR), o("tin_1", 0.5, -0.2, size=(0.1, 0.1, 0.08)), user=True),
  out=["defer"], note="weight is a touch word with no attribute key: reported")

sec(H, "multiword", "florist")
I("can you grab me the bucket of roses", pick(O("rose bucket")),
  scene=S(o("rose-bucket_1", 0.5, 0.2, size=BUCKET), o("bucket_1", 0.5, -0.15, size=BUCKET)),
  out=["rose-bucket_1"], note="'a <vessel> of <contents>' = the vessel named by its contents (README)")

sec(H, "multiword", "bakery")
I("um, pass me the bread knife please", pick(O("bread knife")),
  scene=S(o("bread-knife_1", 0.5, 0.15, size=(0.3, 0.03, 0.02)), o("knife_1", 0.5, -0.1, size=(0.2, 0.03, 0.02)),
          o("bread_1", 0.45, -0.35, size=LOAF)),
  out=["bread-knife_1"], note="a bread knife is neither bread nor any knife here: the compound name")
