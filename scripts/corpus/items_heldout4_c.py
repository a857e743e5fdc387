"""Heldout4 split (session 5; tuned on after its first run), part C (author F4): plurals,
coordination, ellipsis, pronouns and the held object, verbs, unparsed modifiers,
unsupported verbs and plain everyday instructions. Conventions: data/corpus/README.md."""

from build import I, sec
from kit import *

H = "heldout4"


def dest(oid, x, y, size, **kw):
    """A destination that is not picked up (a receptacle / support)."""
    return o(oid, x, y, size=size, graspable=False, receptacle=True, **kw)


# --------------------------------------------------------------- plurals
sec(H, "plural", "hotel-housekeeping")
I("Put both pillows on the bed.", put(O("pillow", n=2), on(O("bed"))),
  scene=S(*row("pillow", 2, x=0.35, y0=0.15, dy=-0.3, size=(0.15, 0.1, 0.06)),
          dest("bed_1", 0.75, 0.0, (0.4, 0.5, 0.1))),
  out=[["pillow_1", "pillow_2"], "bed_1", ["pillow_1", "pillow_2"], "bed_1"], note="exactly two pillows")
I("Put all the towels in the hamper.", put(O("towel", n="all"), in_(O("hamper"))),
  scene=S(*row("towel", 3, x=0.35, size=(0.2, 0.1, 0.04)), dest("hamper_1", 0.75, 0.0, (0.35, 0.35, 0.3))),
  out=[["towel_1", "towel_2", "towel_3"], "hamper_1"] * 3, note="every towel, one pair per towel")

I("Hi there, could you pop the little shampoo bottles into the caddy for me?",
  put(O("shampoo bottle", s="small", n="all"), in_(O("caddy"))),
  scene=S(o("shampoo-bottle_1", 0.35, 0.25, size=(0.04, 0.04, 0.09), size_attr="small"),
          o("shampoo-bottle_2", 0.35, 0.05, size=(0.04, 0.04, 0.09), size_attr="small"),
          o("shampoo-bottle_3", 0.35, -0.2, size=(0.07, 0.07, 0.2), size_attr="large"),
          dest("caddy_1", 0.7, 0.0, (0.3, 0.15, 0.1))),
  out=[["shampoo-bottle_1", "shampoo-bottle_2"], "caddy_1"] * 2,
  note="'pop X into Y' = put; 'little' = small; a bare plural = all the small ones (two), not the large bottle")

sec(H, "plural", "mechanic")
I("Put the three sockets in the tray.", put(O("socket", n=3), in_(O("tray"))),
  scene=S(*row("socket", 4, x=0.35, dy=-0.15, size=(0.03, 0.03, 0.04)), dest("tray_1", 0.7, 0.0, (0.3, 0.22, 0.03))),
  out=["defer"], note="'the three sockets' but four on the bench: the count does not match")

sec(H, "plural", "pharmacy")
I("Put the two white bottles on the tray.", put(O("bottle", "white", n=2), on(O("tray"))),
  scene=S(*row("bottle", 3, x=0.35, colors=["white", "brown", "white"], size=(0.05, 0.05, 0.1)),
          dest("tray_1", 0.7, 0.0, (0.3, 0.22, 0.03))),
  out=[["bottle_1", "bottle_3"], "tray_1", ["bottle_1", "bottle_3"], "tray_1"], note="two white bottles, one brown")

sec(H, "plural", "classroom")
I("Okay everyone, let's put the rulers in the bin.", put(O("ruler", n="all"), in_(O("bin"))),
  scene=S(*row("ruler", 3, x=0.35, size=(0.03, 0.15, 0.005)), dest("bin_1", 0.75, 0.0, (0.25, 0.35, 0.25))),
  out=[["ruler_1", "ruler_2", "ruler_3"], "bin_1"] * 3, note="'let's' is a request frame; a bare plural = all")

sec(H, "plural", "cafe-barista")
I("stack both cups on the tray", put(O("cup", n=2), on(O("tray"))),
  scene=S(*row("cup", 2, x=0.35, y0=0.15, dy=-0.3), dest("tray_1", 0.7, 0.0, (0.3, 0.22, 0.03))),
  out=[["cup_1", "cup_2"], "tray_1", ["cup_1", "cup_2"], "tray_1"], note="'stack X on Y' = put on")

sec(H, "plural", "stage-crew")
I("Put all three swords in the trunk.", put(O("sword", n=3), in_(O("trunk"))),
  scene=S(*col("sword", 3, x0=0.25, dx=0.1, size=(0.06, 0.5, 0.03)), dest("trunk_1", 0.75, 0.0, (0.3, 0.6, 0.25))),
  out=[["sword_1", "sword_2", "sword_3"], "trunk_1"] * 3, note="exactly three swords")

# --------------------------------------------------------------- coordination
sec(H, "coordination", "hotel-housekeeping")
I("Put the shampoo and the conditioner in the caddy.",
  put(O("shampoo"), in_(O("caddy"))), put(O("conditioner"), in_(O("caddy"))),
  scene=S(o("shampoo_1", 0.35, 0.15, size=(0.06, 0.06, 0.18)), o("conditioner_1", 0.35, -0.15, size=(0.06, 0.06, 0.18)),
          dest("caddy_1", 0.7, 0.0, (0.3, 0.15, 0.1))),
  out=["shampoo_1", "caddy_1", "conditioner_1", "caddy_1"], note="two pick/place pairs into the one caddy")

sec(H, "coordination", "mechanic")
I("Put the hammer on the shelf and the chisel in the drawer.",
  put(O("hammer"), on(O("shelf"))), put(O("chisel"), in_(O("drawer"))),
  scene=S(o("hammer_1", 0.35, 0.15, size=(0.3, 0.04, 0.04)), o("chisel_1", 0.35, -0.15, size=(0.2, 0.03, 0.03)),
          dest("shelf_1", 0.75, 0.3, (0.25, 0.4, 0.2)), dest("drawer_1", 0.75, -0.3, (0.3, 0.35, 0.1))),
  out=["hammer_1", "shelf_1", "chisel_1", "drawer_1"], note="two pairs, two destinations")

sec(H, "coordination", "pharmacy")
I("Place the white bottle on the left tray and the brown bottle on the right tray.",
  put(O("bottle", "white"), on(O("tray")), daf=["leftmost"]), put(O("bottle", "brown"), on(O("tray")), daf=["rightmost"]),
  scene=S(o("bottle_1", 0.35, 0.1, "brown", size=(0.05, 0.05, 0.1)), o("bottle_2", 0.35, -0.1, "white", size=(0.05, 0.05, 0.1)),
          o("tray_1", 0.7, 0.3), o("tray_2", 0.7, -0.3), cam=False),
  out=["bottle_2", "tray_1", "bottle_1", "tray_2"], note="robot frame only: the left tray is +y")

sec(H, "coordination", "classroom")
I("Put the glue stick and the scissors in the supply bin.",
  put(O("glue stick"), in_(O("supply bin"))), put(O("scissors"), in_(O("supply bin"))),
  scene=S(o("glue-stick_1", 0.35, 0.15, size=(0.03, 0.03, 0.1)), o("scissors_1", 0.35, -0.15, "red"),
          dest("supply-bin_1", 0.7, 0.0, (0.3, 0.3, 0.15))),
  out=["glue-stick_1", "supply-bin_1", "scissors_1", "supply-bin_1"], note="two pairs into one bin")

sec(H, "coordination", "cafe-barista")
I("Put the oat milk and the almond milk in the fridge.",
  put(O("oat milk"), in_(O("fridge"))), put(O("almond milk"), in_(O("fridge"))),
  scene=S(o("oat-milk_1", 0.35, 0.15, size=(0.07, 0.07, 0.2)), o("almond-milk_1", 0.35, -0.15, size=(0.07, 0.07, 0.2)),
          dest("fridge_1", 0.75, 0.0, (0.4, 0.5, 0.5))),
  out=["oat-milk_1", "fridge_1", "almond-milk_1", "fridge_1"], note="two cartons, one fridge")
I("Put the mug and the saucer in the sink.", put(O("mug"), in_(O("sink"))), put(O("saucer"), in_(O("sink"))),
  scene=S(o("mug_1", 0.35, 0.25), o("saucer_1", 0.35, 0.0, size=(0.14, 0.14, 0.02)),
          o("saucer_2", 0.35, -0.25, size=(0.14, 0.14, 0.02)), dest("sink_1", 0.75, 0.0, (0.4, 0.4, 0.15))),
  out=["mug_1", "sink_1", "defer"], note="the mug goes first; then two saucers: 'the saucer' is ambiguous")

sec(H, "coordination", "stage-crew")
I("Thanks crew. Lantern goes on the stool and the crown on the cushion, go.",
  put(O("lantern"), on(O("stool"))), put(O("crown"), on(O("cushion"))),
  scene=S(o("lantern_1", 0.35, 0.2, size=(0.1, 0.1, 0.2)), o("crown_1", 0.35, -0.15, "gold", size=(0.15, 0.15, 0.1)),
          dest("stool_1", 0.75, 0.3, (0.25, 0.25, 0.3)), dest("cushion_1", 0.75, -0.25, (0.3, 0.3, 0.08), color="red")),
  out=["lantern_1", "stool_1", "crown_1", "cushion_1"],
  note="'thanks crew' and the closing 'go' are stage calls; 'X goes on Y' = put; the article-less 'Lantern' is the lantern")
I("Put the crown on the cushion and the sword on the rack.",
  put(O("crown"), on(O("cushion"))), put(O("sword"), on(O("rack"))),
  scene=S(o("crown_1", 0.35, 0.15, "gold", size=(0.15, 0.15, 0.1)), o("sword_1", 0.35, -0.2, size=(0.06, 0.5, 0.03)),
          dest("cushion_1", 0.75, 0.3, (0.3, 0.3, 0.08), color="red"), dest("rack_1", 0.75, -0.25, (0.25, 0.6, 0.12))),
  out=["crown_1", "cushion_1", "sword_1", "rack_1"], note="two pairs")

# --------------------------------------------------------------- ellipsis
sec(H, "ellipsis", "hotel-housekeeping")
I("Put the soap on the tray and the shampoo too.", put(O("soap"), on(O("tray"))), put(O("shampoo"), on(DEST)),
  scene=S(o("soap_1", 0.35, 0.15, size=(0.08, 0.05, 0.03)), o("shampoo_1", 0.35, -0.15, size=(0.06, 0.06, 0.18)),
          o("tray_1", 0.7, 0.0), o("tray_2", 0.7, 0.4)),
  out=["soap_1", "defer"], note="the soap is picked; two trays: the first destination 'the tray' is ambiguous")
I("Put the soap on the silver tray and the lotion too.",
  put(O("soap"), on(O("tray", "silver"))), put(O("lotion"), on(DEST)),
  scene=S(o("soap_1", 0.35, 0.15, size=(0.08, 0.05, 0.03)), o("lotion_1", 0.35, -0.15, size=(0.06, 0.06, 0.18)),
          o("tray_1", 0.7, 0.0, "silver"), o("tray_2", 0.7, 0.4, "black")),
  out=["soap_1", "tray_1", "lotion_1", "tray_1"], note="'... too' = the same destination instance (the silver tray)")

sec(H, "ellipsis", "mechanic")
I("Put the wrench on the shelf and the ratchet next to it.",
  put(O("wrench"), on(O("shelf"))), put(O("ratchet"), nxt(DEST)),
  scene=S(o("wrench_1", 0.35, 0.15, size=(0.2, 0.04, 0.02)), o("ratchet_1", 0.35, -0.15, size=(0.22, 0.04, 0.03)),
          dest("shelf_1", 0.75, 0.0, (0.25, 0.4, 0.2))),
  out=["wrench_1", "shelf_1", "ratchet_1", "shelf_1"], note="'next to it' right after a place = next to the destination")

sec(H, "ellipsis", "pharmacy")
I("Put the inhaler in the bag, the nasal spray as well.",
  put(O("inhaler"), in_(O("bag"))), put(O("nasal spray"), in_(DEST)),
  scene=S(o("inhaler_1", 0.35, 0.15, "blue", size=(0.04, 0.06, 0.1)), o("nasal-spray_1", 0.35, -0.15, size=(0.04, 0.04, 0.12)),
          dest("bag_1", 0.7, 0.0, (0.25, 0.15, 0.2), color="white"), dest("bag_2", 0.7, 0.4, (0.25, 0.15, 0.2), color="white")),
  out=["inhaler_1", "defer"], note="the inhaler is picked; two white bags: the first destination is ambiguous")

sec(H, "ellipsis", "classroom")
I("Put the globe on the desk and the ruler to its left.",
  put(O("globe"), on(O("desk"))), put(O("ruler"), left(DEST)),
  scene=S(o("globe_1", 0.35, 0.15, size=(0.15, 0.15, 0.2)), o("ruler_1", 0.35, -0.15, size=(0.03, 0.3, 0.005)),
          dest("desk_1", 0.75, 0.0, (0.3, 0.4, 0.05))),
  out=["globe_1", "desk_1", "ruler_1", "defer"],
  note="'to its left' = left of the desk; no cue and the camera across: the goal differs by frame")

sec(H, "ellipsis", "stage-crew")
I("Set the lantern on the stool and the candle to its right, from your side.",
  put(O("lantern"), on(O("stool")), cue="robot"), put(O("candle"), right(DEST), cue="robot"),
  scene=S(o("lantern_1", 0.35, 0.15, size=(0.1, 0.1, 0.2)), o("candle_1", 0.35, -0.15, size=(0.04, 0.04, 0.2)),
          dest("stool_1", 0.75, 0.1, (0.25, 0.25, 0.3))),
  out=["lantern_1", "stool_1", "candle_1", "stool_1"], note="robot cue for the whole sentence; right of the stool = -y")

# --------------------------------------------------------------- pronouns and the held object
sec(H, "pronoun", "hotel-housekeeping")
I("Pick up the pillow and put it on the chair.", put(O("pillow"), on(O("chair"))),
  scene=S(o("pillow_1", 0.35, 0.1, size=(0.15, 0.1, 0.06)), dest("chair_1", 0.75, 0.0, (0.4, 0.4, 0.45)),
          o("towel_1", 0.4, -0.25, "white", size=(0.2, 0.1, 0.04))),
  out=["pillow_1", "chair_1"], note="'it' = the pillow just picked")

sec(H, "pronoun", "mechanic")
I("Put the one you're holding in the drawer.", place(HELD, in_(O("drawer"))),
  scene=S(o("wrench_1", 0.3, 0.0, size=(0.2, 0.04, 0.02), z=0.3), o("wrench_2", 0.4, -0.2, size=(0.2, 0.04, 0.02)),
          dest("drawer_1", 0.75, 0.0, (0.3, 0.35, 0.1)), held="wrench_1"),
  out=["drawer_1"], note="the held object (wrench_1), not the other wrench on the bench")

sec(H, "pronoun", "pharmacy")
I("Grab the inhaler and drop it in the bag.", put(O("inhaler"), in_(O("bag"))),
  scene=S(o("inhaler_1", 0.35, 0.1, "blue", size=(0.04, 0.06, 0.1)), dest("bag_1", 0.7, 0.0, (0.25, 0.15, 0.2)),
          o("scale_1", 0.45, -0.3, size=(0.15, 0.15, 0.05), graspable=False)),
  out=["inhaler_1", "bag_1"], note="'it' = the inhaler")

sec(H, "pronoun", "classroom")
I("Put it on my desk.", place(HELD, on(O("desk"))),
  scene=S(o("eraser_1", 0.3, 0.0, size=(0.12, 0.05, 0.03), z=0.3), o("eraser_2", 0.4, -0.2, size=(0.12, 0.05, 0.03)),
          dest("desk_1", 0.75, 0.0, (0.3, 0.4, 0.05)), held="eraser_1"),
  out=["desk_1"], note="'it' with something held = the held eraser")

sec(H, "pronoun", "cafe-barista")
I("Grab that one for me.", pick(O("object")),
  scene=S(o("cup_1", 0.5, 0.2), o("pitcher_1", 0.5, 0.0, size=(0.1, 0.1, 0.15)), o("lid_1", 0.5, -0.2, size=(0.09, 0.09, 0.01))),
  out=["defer"], note="'that one' without a noun and nothing held: category object; three objects fit")

sec(H, "pronoun", "stage-crew")
I("Go to the lantern and pick it up.", pick(O("lantern")),
  scene=S(o("lantern_1", 0.5, 0.1, size=(0.1, 0.1, 0.2)), o("candle_1", 0.5, -0.2, size=(0.04, 0.04, 0.2))),
  out=["lantern_1"], note="'go to X and pick it up' = pick X")

# --------------------------------------------------------------- verbs
sec(H, "verb", "hotel-housekeeping")
I("Fetch me the bath mat.", pick(O("bath mat")),
  scene=S(o("bath-mat_1", 0.5, 0.1, "white", size=(0.3, 0.2, 0.02)), o("towel_1", 0.5, -0.25, "white", size=(0.2, 0.1, 0.04))),
  out=["bath-mat_1"], note="fetch me = pick")

sec(H, "verb", "mechanic")
I("Slide the oil can next to the jack.", put(O("oil can"), nxt(O("jack"))),
  scene=S(o("oil-can_1", 0.35, 0.15, size=(0.08, 0.08, 0.15)), o("jack_1", 0.65, -0.15, "red", size=(0.3, 0.15, 0.12),
                                                                   graspable=False)),
  out=["oil-can_1", "jack_1"], note="slide X next to Y = put")
I("Stack the oil filter on the box.", put(O("oil filter"), on(O("box"))),
  scene=S(o("oil-filter_1", 0.35, 0.15, size=(0.09, 0.09, 0.1)), o("box_1", 0.65, -0.1, size=(0.2, 0.2, 0.15))),
  out=["oil-filter_1", "box_1"], note="stack X on Y = put on")

sec(H, "verb", "pharmacy")
I("Lift the tray off the scale.", pick(O("tray"), on(O("scale"))),
  scene=S(o("scale_1", 0.5, 0.2, size=(0.35, 0.25, 0.05), graspable=False), o("tray_1", 0.5, 0.2, z=0.065),
          o("tray_2", 0.45, -0.25)),
  out=["tray_1"], note="lift = pick; 'off' a support = on: tray_1 lies on the scale")

sec(H, "verb", "classroom")
I("Drop the eraser in the bin.", put(O("eraser"), in_(O("bin"))),
  scene=S(o("eraser_1", 0.35, 0.1, size=(0.12, 0.05, 0.03)), dest("bin_1", 0.7, -0.1, (0.25, 0.35, 0.25))),
  out=["eraser_1", "bin_1"], note="drop X in Y = put")

sec(H, "verb", "cafe-barista")
I("bring me the tamper", pick(O("tamper")),
  scene=S(o("tamper_1", 0.5, 0.1, size=(0.06, 0.06, 0.09)), o("portafilter_1", 0.5, -0.2, size=(0.25, 0.08, 0.06))),
  out=["tamper_1"], note="bring me = pick")

I("Pop the lid on the cup.", put(O("lid"), on(O("cup"))),
  scene=S(o("lid_1", 0.35, 0.15, size=(0.09, 0.09, 0.01)), o("cup_1", 0.6, -0.1), o("pitcher_1", 0.6, 0.3, size=(0.1, 0.1, 0.15))),
  out=["lid_1", "cup_1"], note="'pop X on Y' = put")

sec(H, "verb", "stage-crew")
I("Set the skull on the desk.", put(O("skull"), on(O("desk"))),
  scene=S(o("skull_1", 0.35, 0.15, "white", size=(0.12, 0.15, 0.15)), dest("desk_1", 0.75, -0.1, (0.3, 0.4, 0.05))),
  out=["skull_1", "desk_1"], note="set X on Y = put")

# --------------------------------------------------------------- unparsed modifiers
sec(H, "unparsed", "hotel-housekeeping")
I("Grab the folded towel.", pick(O("towel"), un=["folded"]),
  scene=S(*row("towel", 2, y0=0.15, dy=-0.3, colors=["white", "white"], size=(0.2, 0.1, 0.04))), out=["defer"],
  note="'folded' has no attribute key: reported, never executed")
I("Take the towel with the hotel logo.", pick(O("towel"), un=["hotel logo"]),
  scene=S(*row("towel", 2, y0=0.15, dy=-0.3, colors=["white", "white"], size=(0.2, 0.1, 0.04))), out=["defer"],
  note="'with the hotel logo': the modifier is reported from its first content word")

sec(H, "unparsed", "mechanic")
I("Pass me the 10 mm socket.", pick(O("socket"), un=["10 mm"]),
  scene=S(*row("socket", 3, size=(0.03, 0.03, 0.04))), out=["defer"], note="a measurement has no attribute key")
I("Grab the greasy rag and toss it in the bin.", put(O("rag"), in_(O("bin")), un=["greasy"]),
  scene=S(o("rag_1", 0.35, 0.15, "red", size=(0.2, 0.2, 0.02)), o("rag_2", 0.35, -0.15, "red", size=(0.2, 0.2, 0.02)),
          dest("bin_1", 0.7, 0.0, (0.25, 0.35, 0.25))), out=["defer"],
  note="'greasy' is reported on the pick: it never executes")

I("Grab the 3/8 ratchet.", pick(O("ratchet"), un=["3/8"]),
  scene=S(*row("ratchet", 2, y0=0.15, dy=-0.3, size=(0.22, 0.04, 0.03))), out=["defer"],
  note="a drive size is a measurement: reported")

sec(H, "unparsed", "pharmacy")
I("Take the expired bottle.", pick(O("bottle"), un=["expired"]),
  scene=S(*row("bottle", 3, colors=["white", "white", "white"])), out=["defer"], note="'expired' cannot be carried")
I("Hand me the 500 milligram bottle.", pick(O("bottle"), un=["500 milligram"]),
  scene=S(*row("bottle", 2, y0=0.15, dy=-0.3)), out=["defer"], note="a dose has no attribute key")

sec(H, "unparsed", "classroom")
I("Pass me the marker with the cap off.", pick(O("marker"), un=["cap off"]),
  scene=S(*row("marker", 3, colors=["blue", "blue", "blue"])), out=["defer"],
  note="'with the cap off' is reported from 'cap'")

sec(H, "unparsed", "cafe-barista")
I("Grab the cup with the lid on it.", pick(O("cup"), un=["lid on it"]),
  scene=S(o("cup_1", 0.5, 0.15), o("lid_1", 0.5, 0.15, size=(0.09, 0.09, 0.01), z=0.105), o("cup_2", 0.5, -0.15)),
  out=["defer"], note="'with the lid on it' is a 'with' modifier: reported")
I("Grab the cup with the blue sleeve.", pick(O("cup"), un=["blue sleeve"]),
  scene=S(o("cup_1", 0.5, 0.15, "white"), o("cup_2", 0.5, -0.15, "white")), out=["defer"],
  note="a colour of a part is reported with its noun, not an attribute of the cup")

sec(H, "unparsed", "stage-crew")
I("Take the lantern from stage left.", pick(O("lantern"), un=["stage left"]),
  scene=S(*row("lantern", 2, y0=0.15, dy=-0.3, size=(0.1, 0.1, 0.2)), cam=False), out=["defer"],
  note="'stage left' is a stage frame the program has no cue for: reported")

sec(H, "unparsed", "hotel-housekeeping")
I("Grab the towel that's still damp.", pick(O("towel"), un=["still damp"]),
  scene=S(*row("towel", 3, colors=["white", "white", "white"], size=(0.2, 0.1, 0.04))), out=["defer"],
  note="a degree word belongs to the reported modifier; 'that's' is not part of the span")

sec(H, "unparsed", "mechanic")
I("Grab the wrench with the red handle.", pick(O("wrench"), un=["red handle"]),
  scene=S(*row("wrench", 2, y0=0.15, dy=-0.3, size=(0.2, 0.04, 0.02))), out=["defer"],
  note="the colour of a part is reported with its noun")

sec(H, "unparsed", "pharmacy")
I("Take the bottle with the childproof cap.", pick(O("bottle"), un=["childproof cap"]),
  scene=S(*row("bottle", 2, y0=0.15, dy=-0.3)), out=["defer"], note="a 'with' modifier the program cannot carry")

sec(H, "unparsed", "classroom")
I("Pass me a marker that still works.", pick(O("marker"), un=["still works"]),
  scene=S(*row("marker", 3, colors=["black", "black", "black"])), out=["defer"],
  note="a relative clause the program cannot carry: reported from its first content word")

sec(H, "unparsed", "cafe-barista")
I("grab the pitcher that's half full", pick(O("pitcher"), un=["half full"]),
  scene=S(o("pitcher_1", 0.5, 0.15, size=(0.1, 0.1, 0.15)), o("pitcher_2", 0.5, -0.15, size=(0.1, 0.1, 0.15))),
  out=["defer"], note="fill level has no attribute key")

sec(H, "unparsed", "stage-crew")
I("Take the sword from upstage.", pick(O("sword"), un=["upstage"]),
  scene=S(o("sword_1", 0.3, 0.0, size=(0.06, 0.5, 0.03)), o("sword_2", 0.7, 0.0, size=(0.06, 0.5, 0.03)), cam=False),
  out=["defer"], note="'upstage' names the stage frame: reported, though a reader might guess 'the back'")

# --------------------------------------------------------------- unsupported verbs
sec(H, "verb-unsupported", "hotel-housekeeping")
I("Fold the towels on the bed.", err=True,
  scene=S(*row("towel", 2, x=0.7, y0=0.15, dy=-0.3, size=(0.2, 0.1, 0.04), z=0.12),
          dest("bed_1", 0.7, 0.0, (0.4, 0.5, 0.1))), out=["defer"], note="folding is not a pick or a place")

sec(H, "verb-unsupported", "mechanic")
I("Tighten the bolt on the vise.", err=True,
  scene=S(o("vise_1", 0.5, 0.0, size=(0.15, 0.12, 0.12), graspable=False), o("bolt_1", 0.5, 0.0, size=(0.02, 0.02, 0.05), z=0.145)),
  out=["defer"], note="tightening is unsupported")

sec(H, "verb-unsupported", "pharmacy")
I("Open the pill bottle.", err=True, scene=S(o("pill-bottle_1", 0.5, 0.0, size=(0.05, 0.05, 0.09))), out=["defer"],
  note="open is unsupported")

sec(H, "verb-unsupported", "cafe-barista")
I("Steam the milk in the pitcher.", err=True)
I("Put the pitcher in the sink and rinse it.", put(O("pitcher"), in_(O("sink"))), top=["rinse it"],
  scene=S(o("pitcher_1", 0.35, 0.1, size=(0.1, 0.1, 0.15)), dest("sink_1", 0.75, 0.0, (0.4, 0.4, 0.15))),
  out=["pitcher_1", "sink_1"], note="the unsupported clause after the put is a top-level span; the put does not depend on it")

sec(H, "verb-unsupported", "classroom")
I("Erase the whiteboard, please.", err=True)
I("Open the drawer and put the chalk in it.", err=True,
  scene=S(o("chalk_1", 0.35, 0.0, "white", size=(0.08, 0.015, 0.015)), dest("drawer_1", 0.75, 0.0, (0.3, 0.35, 0.1))),
  out=["defer"], note="the put depends on the unsupported opening: the whole instruction is an error")

# --------------------------------------------------------------- plain everyday instructions
sec(H, "plain", "hotel-housekeeping")
I("Grab the ice bucket.", pick(O("ice bucket")),
  scene=S(o("ice-bucket_1", 0.5, 0.15, "silver", size=(0.15, 0.15, 0.2)), o("tissue-box_1", 0.5, -0.2, size=(0.2, 0.12, 0.1))),
  out=["ice-bucket_1"], note="one ice bucket")
I("Put the hair dryer on the shelf.", put(O("hair dryer"), on(O("shelf"))),
  scene=S(o("hair-dryer_1", 0.35, 0.1, "black", size=(0.22, 0.08, 0.2)), dest("shelf_1", 0.75, -0.1, (0.25, 0.4, 0.2))),
  out=["hair-dryer_1", "shelf_1"], note="one of each")

sec(H, "plain", "mechanic")
I("Hand me the hammer.", pick(O("hammer")),
  scene=S(o("hammer_1", 0.5, 0.15, size=(0.3, 0.04, 0.04)), o("chisel_1", 0.5, -0.15, size=(0.2, 0.03, 0.03))),
  out=["hammer_1"], note="one hammer")
I("put the spark plug in the tray", put(O("spark plug"), in_(O("tray"))),
  scene=S(o("spark-plug_1", 0.35, 0.1, size=(0.02, 0.02, 0.08)), o("bolt_1", 0.4, -0.2, size=(0.02, 0.02, 0.05)),
          dest("tray_1", 0.7, 0.0, (0.3, 0.22, 0.03))),
  out=["spark-plug_1", "tray_1"], note="one spark plug")

sec(H, "plain", "pharmacy")
I("Pass me the label printer.", pick(O("label printer")),
  scene=S(o("label-printer_1", 0.5, 0.15, size=(0.15, 0.1, 0.08)), o("scale_1", 0.5, -0.2, size=(0.15, 0.15, 0.05))),
  out=["label-printer_1"], note="one label printer")
I("Put the prescription bag in the basket.", put(O("prescription bag"), in_(O("basket"))),
  scene=S(o("prescription-bag_1", 0.35, 0.1, "white", size=(0.15, 0.08, 0.2)), dest("basket_1", 0.7, -0.1, (0.3, 0.22, 0.12))),
  out=["prescription-bag_1", "basket_1"], note="one of each")

I("Put the amoxicillin on the counting tray.", put(O("amoxicillin"), on(O("counting tray"))),
  scene=S(o("amoxicillin_1", 0.35, 0.15, size=(0.05, 0.05, 0.09)), o("ibuprofen_1", 0.35, -0.15, size=(0.05, 0.05, 0.09)),
          dest("counting-tray_1", 0.7, 0.0, (0.2, 0.12, 0.02))),
  out=["amoxicillin_1", "counting-tray_1"], note="a drug's name is the category the detector reads off the label")

sec(H, "plain", "classroom")
I("Put the globe on the shelf, please.", put(O("globe"), on(O("shelf"))),
  scene=S(o("globe_1", 0.35, 0.1, size=(0.15, 0.15, 0.2)), dest("shelf_1", 0.75, -0.1, (0.3, 0.4, 0.2))),
  out=["globe_1", "shelf_1"], note="one of each")
I("Hand me the stapler.", pick(O("stapler")),
  scene=S(o("stapler_1", 0.5, 0.15, "black", size=(0.15, 0.04, 0.05)), o("eraser_1", 0.5, -0.15, size=(0.12, 0.05, 0.03))),
  out=["stapler_1"], note="one stapler")

sec(H, "plain", "cafe-barista")
I("Put the portafilter on the tray.", put(O("portafilter"), on(O("tray"))),
  scene=S(o("portafilter_1", 0.35, 0.1, size=(0.25, 0.08, 0.06)), o("tray_1", 0.7, -0.1)),
  out=["portafilter_1", "tray_1"], note="one of each")
I("grab the tamper for me", pick(O("tamper")),
  scene=S(o("tamper_1", 0.5, 0.15, size=(0.06, 0.06, 0.09)), o("cup_1", 0.5, -0.15)), out=["tamper_1"],
  note="'for me' is politeness")

sec(H, "plain", "stage-crew")
I("Could someone hand me the rose?", pick(O("rose")),
  scene=S(o("rose_1", 0.5, 0.15, "red", size=(0.3, 0.03, 0.03)), o("fan_1", 0.5, -0.15, "red", size=(0.25, 0.03, 0.02))),
  out=["rose_1"], note="a request to the room is a request to the robot")
I("Grab the fan.", pick(O("fan")),
  scene=S(o("fan_1", 0.5, 0.15, "red", size=(0.25, 0.03, 0.02)), o("goblet_1", 0.5, -0.15, size=(0.08, 0.08, 0.15))),
  out=["fan_1"], note="one hand fan")
