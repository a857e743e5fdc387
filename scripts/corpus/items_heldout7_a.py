"""heldout7, part A (author F10, ids 001-099 of each class): the untouched first fresh split
of session 6. Parts A-C together cover every class of data/corpus/README.md plus
``correction``, about a fifth of them plain requests.

Voices new to the corpus, two per file: ``bike-workshop`` (a mechanic at a repair stand:
tyre levers, inner tubes, chain lube, spoke wrenches, allen keys, a parts cabinet) and
``veterinary`` (a vet or nurse in an exam room: syringes, vials, bandage rolls, collars,
carriers, a kidney dish). Part B: ``cocktail-bar``, ``photo-studio``; part C: ``board-games``,
``garage-sale``.

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions and the call format of kit.py / build.py only: no parser, grounder or bench was
run on these items; no parser source, parser test, corpus jsonl or other items file's
sentences were read. Scene frames as in kit.py: robot left = +y, front = nearer the robot
(small x); the standard external camera stands across the table (its left = -y, its front =
large x), and so does a posed user. With no cue, a directional word is read in every frame
the scene offers, so a scene meant to execute one has no camera (``cam=False``); a scene with
the camera whose frames disagree defers. Every object that receives a place is a receptacle
(``receptacle=True`` where its label is no listed container or support) and is sized by
docs/grounding.md's fit rule. A scene with a table region holds ``table_1`` (top at z = 0).

Conventions applied in parts A-C beyond data/corpus/README.md (each consistent with it):

- A photographer's "camera left" / "camera right" is the side as the camera sees it: cue
  ``camera`` with leftmost / rightmost (the studio's camera is the scene's external camera).
- "give it here" / "over here" after a pick is the handing over, consumed; "chuck X in Y"
  = put X in Y; "slide X onto Y" = put on. "ta" (thanks) and "do us a favour and" are
  politeness like "cheers" and "do me a favour and"; "be a star and" / "would you be a
  sweetie and" are request frames like "be a love and".
- "the X farthest from you" (no other landmark) = anchor-free ``backmost`` with the robot cue,
  the mirror of the README's "closest to you"; "second-to-last" = ``last`` rank 2 (README:
  "second from the end"); "X there too" after a put = "X too" (``{ref: destination}``).
- Spoken fillers "yeah", "okay" / "ok", "oh" and "and now" at the start are consumed like the
  README's "ok so"; "mate" and "love" are vocatives.
- Condition and age words ("old", "worn-out", "bent", "scratched", "cracked", "vintage") have
  no attribute key: reported (README: condition words); a price said of an object ("the two
  dollar one", "marked 5 bucks") is a measurement: reported, the span is the price.
- Game pieces are named as said: "meeple", "pawn", "die" (a single one of "dice"); "the dice"
  with no count word is a bare plural (count all).
"""

from build import I, sec
from kit import *

H = "heldout7"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "spoke wrench": (0.08, 0.04, 0.01), "pedal wrench": (0.3, 0.04, 0.01), "chain tool": (0.1, 0.05, 0.04),
    "patch kit": (0.08, 0.05, 0.02), "tyre lever": (0.12, 0.02, 0.01), "pump": (0.06, 0.06, 0.3),
    "inner tube": (0.12, 0.1, 0.05), "parts bin": (0.3, 0.2, 0.12), "crate": (0.35, 0.25, 0.2),
    "allen key": (0.1, 0.02, 0.01), "wheel": (0.4, 0.4, 0.04), "bottle cage": (0.08, 0.05, 0.14),
    "valve cap": (0.02, 0.02, 0.02), "cable": (0.15, 0.1, 0.02), "toolbox": (0.4, 0.2, 0.2),
    "lube bottle": (0.05, 0.05, 0.14), "derailleur": (0.08, 0.06, 0.07), "parts cabinet": (0.3, 0.4, 0.4),
    "drawer": (0.28, 0.36, 0.1), "chain": (0.1, 0.1, 0.03), "chain checker": (0.1, 0.03, 0.01),
    "water bottle": (0.07, 0.07, 0.22), "bell": (0.06, 0.06, 0.04), "parts tray": (0.3, 0.2, 0.04),
    "torque wrench": (0.3, 0.04, 0.03), "adjustable wrench": (0.2, 0.05, 0.02), "chain lube": (0.05, 0.05, 0.14),
    "degreaser": (0.08, 0.08, 0.22), "saddle": (0.28, 0.15, 0.08), "brake lever": (0.12, 0.04, 0.04),
    "syringe": (0.12, 0.02, 0.02), "bandage roll": (0.06, 0.06, 0.05), "muzzle": (0.12, 0.1, 0.08),
    "basket": (0.3, 0.22, 0.12), "leash": (0.14, 0.12, 0.03), "collar": (0.1, 0.1, 0.02),
    "specimen cup": (0.06, 0.06, 0.08), "pill bottle": (0.04, 0.04, 0.08), "dropper": (0.1, 0.02, 0.02),
    "treat jar": (0.12, 0.12, 0.16), "scale": (0.3, 0.25, 0.05), "vial": (0.02, 0.02, 0.05),
    "fridge": (0.4, 0.4, 0.5), "shelf": (0.36, 0.36, 0.02), "nail clippers": (0.12, 0.04, 0.02),
    "nail file": (0.14, 0.02, 0.01), "cone collar": (0.3, 0.3, 0.15), "water bowl": (0.15, 0.15, 0.06),
    "cat carrier": (0.45, 0.3, 0.3), "laundry basket": (0.4, 0.3, 0.25), "towel": (0.25, 0.15, 0.04),
    "otoscope": (0.15, 0.04, 0.04), "stethoscope": (0.2, 0.15, 0.03), "gauze pad": (0.08, 0.08, 0.02),
    "kidney dish": (0.25, 0.12, 0.04), "thermometer": (0.13, 0.02, 0.02), "supply bin": (0.3, 0.2, 0.15),
    "clipboard": (0.3, 0.22, 0.02), "tray": (0.3, 0.22, 0.03), "tick remover": (0.06, 0.02, 0.01),
    "grooming brush": (0.2, 0.07, 0.04), "pill pocket": (0.03, 0.03, 0.02), "ear cleaner": (0.05, 0.05, 0.15),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object whose category comes from the id; sizes from SZ when listed."""
    cat = kw.pop("cat", None) or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, cat=cat, **kw)


def table() -> dict:
    """The work surface as an object (top at z = 0), for table regions."""
    return o("table_1", 0.55, 0.0, cat="table", size=(1.0, 1.2, 0.02), z=-0.01, graspable=False)


# ================================================================ bike-workshop

sec(H, "plain", "bike-workshop")
I("hand me the spoke wrench", pick(O("spoke wrench")),
  scene=S(b("spoke-wrench_1", 0.4, 0.2), b("pedal-wrench_1", 0.45, -0.1), b("chain-tool_1", 0.6, 0.1)),
  out=["spoke-wrench_1"], note="one spoke wrench; the pedal wrench is a different wrench (other modifier)")
I("Can you grab the patch kit for me?", pick(O("patch kit")),
  scene=S(b("patch-kit_1", 0.5, 0.0), b("patch-kit_2", 0.65, -0.2), b("tyre-lever_1", 0.4, 0.25, "blue"),
          b("pump_1", 0.65, 0.3)),
  out=["defer"], note="two identical patch kits and nothing to tell them apart: ambiguous")
I("put the inner tube in the parts bin", put(O("inner tube"), in_(O("parts bin"))),
  scene=S(b("inner-tube_1", 0.4, 0.2), b("parts-bin_1", 0.6, -0.15), b("crate_1", 0.45, -0.45, receptacle=True)),
  out=["inner-tube_1", "parts-bin_1"], note="one inner tube, one parts bin it fits in")
I("Stick the saddle on the shelf mate", put(O("saddle"), on(O("shelf"))),
  scene=S(b("saddle_1", 0.4, 0.0, "black"), b("shelf_1", 0.65, 0.25, size=(0.4, 0.3, 0.02), receptacle=True),
          b("brake-lever_1", 0.4, -0.3)),
  out=["saddle_1", "shelf_1"], note="one saddle, one shelf large enough; 'mate' is a vocative")

sec(H, "ordinal", "bike-workshop")
I("the second allen key from the left, cheers", pick(O("allen key"), af=[("leftmost", 2)]),
  scene=S(*[b(f"allen-key_{i + 1}", 0.5, 0.3 - 0.18 * i) for i in range(4)], cam=False),
  out=["allen-key_2"], note="four keys in a row along y, robot frame only (no camera): second from the robot's left")
I("grab the third tyre lever in from the right",
  pick(O("tyre lever"), af=[("rightmost", 3)]),
  scene=S(*[b(f"tyre-lever_{i + 1}", 0.45, 0.3 - 0.15 * i, "black") for i in range(5)]),
  out=["tyre-lever_3"], note="five levers in one row: the third from either end is the middle one, so the robot's "
                              "and the camera's readings agree")

sec(H, "superlative", "bike-workshop")
I("grab the pump closest to the wheel", pick(O("pump"), closest(O("wheel"))),
  scene=S(b("wheel_1", 0.6, 0.25), b("pump_1", 0.35, 0.1), b("pump_2", 0.45, -0.35)),
  out=["pump_1"], note="pump_1 is 2 cm from the wheel's rim, pump_2 over 30 cm")

sec(H, "middle", "bike-workshop")
I("gimme the middle bottle cage", pick(O("bottle cage"), af=["middle"]),
  scene=S(*[b(f"bottle-cage_{i + 1}", 0.5, 0.25 - 0.25 * i, "black") for i in range(3)]),
  out=["bottle-cage_2"], note="three cages in one row: the middle one is the same in every frame")

sec(H, "negation", "bike-workshop")
I("the tyre lever, not the blue one", pick(O("tyre lever", ex=[X("blue")])),
  scene=S(b("tyre-lever_1", 0.45, 0.2, "blue"), b("tyre-lever_2", 0.45, -0.1, "yellow"), b("pump_1", 0.6, 0.35)),
  out=["tyre-lever_2"], note="two levers; the blue one is excluded")

sec(H, "other", "bike-workshop")
I("put the red valve cap on the tray and the other valve cap in the box",
  put(O("valve cap", "red"), on(O("tray"))), put(O("valve cap", other=True), in_(O("box"))),
  scene=S(b("valve-cap_1", 0.35, 0.15, "red"), b("valve-cap_2", 0.35, -0.15, "black"), b("tray_1", 0.6, 0.25),
          b("box_1", 0.6, -0.25)),
  out=["valve-cap_1", "tray_1", "valve-cap_2", "box_1"],
  note="two valve caps: the red one first, 'the other' is the black one")

sec(H, "correction", "bike-workshop")
I("grab the black cable, no wait, the grey one", pick(O("cable", "gray")),
  scene=S(b("cable_1", 0.4, 0.2, "black"), b("cable_2", 0.4, -0.2, "gray"), b("cable_3", 0.65, 0.0, "red")),
  out=["cable_2"], note="the correction replaces black by grey; one grey cable")

sec(H, "coordination", "bike-workshop")
I("put the chain tool and the spoke wrench in the toolbox",
  put(O("chain tool"), in_(O("toolbox"))), put(O("spoke wrench"), in_(O("toolbox"))),
  scene=S(b("chain-tool_1", 0.35, 0.25), b("spoke-wrench_1", 0.35, -0.05), b("pedal-wrench_1", 0.4, -0.35),
          b("toolbox_1", 0.65, 0.1)),
  out=["chain-tool_1", "toolbox_1", "spoke-wrench_1", "toolbox_1"], note="one of each, both fit the toolbox")

sec(H, "plural", "bike-workshop")
I("put both inner tubes in the crate", put(O("inner tube", n=2), in_(O("crate"))),
  scene=S(b("inner-tube_1", 0.35, 0.2), b("inner-tube_2", 0.35, -0.1), b("crate_1", 0.65, 0.1, receptacle=True)),
  out=[["inner-tube_1", "inner-tube_2"], "crate_1", ["inner-tube_1", "inner-tube_2"], "crate_1"],
  note="exactly two inner tubes: one pick / place pair each")

sec(H, "relation", "bike-workshop")
I("the lube bottle behind the pump", pick(O("lube bottle"), behind(O("pump"))),
  scene=S(b("pump_1", 0.4, 0.0), b("lube-bottle_1", 0.6, 0.0), b("lube-bottle_2", 0.4, 0.3), cam=False),
  out=["lube-bottle_1"], note="robot frame only: lube-bottle_1 is straight behind the pump, _2 beside it")

sec(H, "region", "bike-workshop")
I("put the black derailleur in the middle of the bench", put(O("derailleur", "black"), on(T("center"))),
  scene=S(table(), b("derailleur_1", 0.35, 0.3, "black"), b("derailleur_2", 0.35, -0.3, "silver"),
          b("wheel_1", 0.8, -0.3)),
  out=["derailleur_1", "table_1"], note="the bench is the work surface: its centre; one black derailleur")

sec(H, "part", "bike-workshop")
I("take the chain out of the top drawer of the parts cabinet",
  pick(O("chain"), in_(O("drawer", part="top drawer", of=O("parts cabinet")))),
  scene=S(b("parts-cabinet_1", 0.6, 0.2, z=0.2, graspable=False),
          b("drawer_top", 0.6, 0.2, cat="drawer", z=0.33, part_of="parts-cabinet_1", part="top drawer",
            graspable=False, receptacle=True),
          b("drawer_bottom", 0.6, 0.2, cat="drawer", z=0.1, part_of="parts-cabinet_1", part="bottom drawer",
            graspable=False, receptacle=True),
          b("chain_1", 0.6, 0.25, z=0.3), b("chain_2", 0.6, 0.15, z=0.07)),
  out=["chain_1"], note="two chains, one in each drawer; the top drawer holds chain_1")

sec(H, "multiword", "bike-workshop")
I("hand me the chain checker", pick(O("chain checker")),
  scene=S(b("chain-checker_1", 0.45, 0.2), b("chain-tool_1", 0.45, -0.1), b("chain_1", 0.65, 0.0)),
  out=["chain-checker_1"], note="chain checker, chain tool and chain are three different things")

sec(H, "attribute", "bike-workshop")
I("pick up the steel water bottle", pick(O("water bottle", m="metal")),
  scene=S(b("water-bottle_1", 0.45, 0.2, material="plastic"), b("water-bottle_2", 0.45, -0.15, material="metal"),
          b("bottle-cage_1", 0.65, 0.0)),
  out=["water-bottle_2"], note="steel = metal; the other bottle is plastic")

sec(H, "cue-scope", "bike-workshop")
I("from where I'm standing, put the left pump by the wheel",
  put(O("pump"), near(O("wheel")), af=["leftmost"], cue="user"),
  scene=S(b("pump_1", 0.4, 0.25), b("pump_2", 0.4, -0.25), b("wheel_1", 0.65, 0.0), user=True),
  out=["pump_2", "wheel_1"], note="the user stands across the table: their left is -y, pump_2; the cue holds for "
                                 "both steps")

sec(H, "pronoun", "bike-workshop")
I("grab the bell and stick it in the parts tray", put(O("bell"), in_(O("parts tray"))),
  scene=S(b("bell_1", 0.4, 0.2, "silver"), b("brake-lever_1", 0.4, -0.1), b("parts-tray_1", 0.65, 0.0)),
  out=["bell_1", "parts-tray_1"], note="'it' is the held bell; the tray holds it")

sec(H, "verb", "bike-workshop")
I("Fetch the torque wrench", pick(O("torque wrench")),
  scene=S(b("torque-wrench_1", 0.45, 0.15), b("adjustable-wrench_1", 0.45, -0.2), b("pedal-wrench_1", 0.65, 0.1)),
  out=["torque-wrench_1"], note="three different wrenches, one torque wrench")
I("chuck the patch kit in the crate", put(O("patch kit"), in_(O("crate"))),
  scene=S(b("patch-kit_1", 0.35, 0.1), b("crate_1", 0.65, -0.1, receptacle=True), b("inner-tube_1", 0.35, -0.3)),
  out=["patch-kit_1", "crate_1"], note="chuck X in Y = put; one patch kit")

sec(H, "verb-unsupported", "bike-workshop")
I("pump up the front tyre", err=True,
  scene=S(b("wheel_1", 0.5, 0.2), b("pump_1", 0.4, -0.2)), out=["defer"],
  note="inflating is no pick or place: an error, nothing executes")

sec(H, "typo", "bike-workshop")
I("grab teh chian lube", pick(O("chain lube")),
  scene=S(b("chain-lube_1", 0.45, 0.15), b("degreaser_1", 0.45, -0.15)),
  out=["chain-lube_1"], note="typos corrected; one chain lube beside a degreaser")

sec(H, "unparsed", "bike-workshop")
I("grab the worn-out chain", pick(O("chain"), un=["worn-out"]),
  scene=S(b("chain_1", 0.45, 0.2), b("chain_2", 0.45, -0.2)),
  out=["defer"], note="'worn-out' has no slot: reported, the pick clarifies")

sec(H, "politeness", "bike-workshop")
I("do us a favour and pass the adjustable wrench, ta", pick(O("adjustable wrench")),
  scene=S(b("adjustable-wrench_1", 0.45, 0.1), b("torque-wrench_1", 0.45, -0.25)),
  out=["adjustable-wrench_1"], note="request frame and 'ta' consumed; one adjustable wrench")

# ================================================================ veterinary

sec(H, "plain", "veterinary")
I("Hand me the stethoscope.", pick(O("stethoscope")),
  scene=S(b("stethoscope_1", 0.45, 0.1), b("otoscope_1", 0.45, -0.2), b("clipboard_1", 0.7, 0.2)),
  out=["stethoscope_1"], note="one stethoscope")
I("Put the gauze pad on the tray, please.", put(O("gauze pad"), on(O("tray"))),
  scene=S(b("gauze-pad_1", 0.35, 0.2), b("tray_1", 0.6, -0.1), b("bandage-roll_1", 0.35, -0.3)),
  out=["gauze-pad_1", "tray_1"], note="one gauze pad, one tray")
I("Put the bandage roll in the supply bin.", put(O("bandage roll"), in_(O("supply bin"))),
  scene=S(b("bandage-roll_1", 0.35, 0.1, "blue"), b("supply-bin_1", 0.65, -0.1, receptacle=True),
          b("syringe_1", 0.35, -0.25)),
  out=["bandage-roll_1", "supply-bin_1"], note="one bandage roll, one bin")
I("Pass me the grooming brush", pick(O("grooming brush")),
  scene=S(b("grooming-brush_1", 0.5, 0.0), b("grooming-brush_2", 0.35, -0.25), b("nail-clippers_1", 0.4, 0.3)),
  out=["defer"], note="two grooming brushes, nothing said to choose: ambiguous")

sec(H, "ordinal", "veterinary")
I("take the third syringe from the right", pick(O("syringe"), af=[("rightmost", 3)]),
  scene=S(*[b(f"syringe_{i + 1}", 0.45, 0.3 - 0.2 * i) for i in range(4)]),
  out=["defer"], note="four syringes in a row and the camera across: the robot's third from the right is syringe_2, "
                      "the camera's is syringe_3; the frames disagree")

sec(H, "superlative", "veterinary")
I("the smallest bandage roll please", pick(O("bandage roll"), af=["smallest"]),
  scene=S(b("bandage-roll_1", 0.45, 0.25, size=(0.08, 0.08, 0.1)), b("bandage-roll_2", 0.45, 0.0,
          size=(0.05, 0.05, 0.05)), b("bandage-roll_3", 0.45, -0.25, size=(0.07, 0.07, 0.08))),
  out=["bandage-roll_2"], note="bandage-roll_2 is clearly the smallest box")

sec(H, "negation", "veterinary")
I("the muzzle that isn't in the basket", pick(O("muzzle"), in_(O("basket"), neg=True)),
  scene=S(b("basket_1", 0.6, 0.2), b("muzzle_1", 0.6, 0.2, z=0.045), b("muzzle_2", 0.4, -0.2)),
  out=["muzzle_2"], note="muzzle_1 sits in the basket, muzzle_2 on the table")

sec(H, "exclusion", "veterinary")
I("any leash except the red one", pick(O("leash", ex=[X("red")])),
  scene=S(b("leash_1", 0.45, 0.2, "red"), b("leash_2", 0.45, -0.15, "green"), b("collar_1", 0.65, 0.0, "red")),
  out=["leash_2"], note="two leashes, the red one excluded")

sec(H, "correction", "veterinary")
I("Take the green collar, sorry, I mean the purple collar.", pick(O("collar", "purple")),
  scene=S(b("collar_1", 0.4, 0.25, "green"), b("collar_2", 0.4, 0.0, "purple"), b("collar_3", 0.4, -0.25, "blue")),
  out=["collar_2"], note="the later phrase replaces the green one")

sec(H, "coordination", "veterinary")
I("Put the thermometer on the tray and the gauze pad in the kidney dish.",
  put(O("thermometer"), on(O("tray"))), put(O("gauze pad"), in_(O("kidney dish"))),
  scene=S(b("thermometer_1", 0.35, 0.25), b("gauze-pad_1", 0.35, -0.05), b("tray_1", 0.65, 0.25),
          b("kidney-dish_1", 0.65, -0.2, receptacle=True)),
  out=["thermometer_1", "tray_1", "gauze-pad_1", "kidney-dish_1"], note="two pairs; the pad fits the dish")

sec(H, "plural", "veterinary")
I("grab all the specimen cups", pick(O("specimen cup", n="all")),
  scene=S(b("specimen-cup_1", 0.4, 0.25), b("specimen-cup_2", 0.4, 0.05), b("specimen-cup_3", 0.4, -0.15),
          b("syringe_1", 0.65, 0.0)),
  out=[["specimen-cup_1", "specimen-cup_2", "specimen-cup_3"], "defer"],
  note="one gripper: the first cup is picked, the second pick waits (nothing placed)")

sec(H, "ellipsis", "veterinary")
I("put the pill bottle on the tray and the dropper next to it",
  put(O("pill bottle"), on(O("tray"))), put(O("dropper"), nxt(DEST)),
  scene=S(b("pill-bottle_1", 0.35, 0.25), b("dropper_1", 0.35, -0.1), b("tray_1", 0.65, 0.0),
          b("kidney-dish_1", 0.4, -0.4)),
  out=["pill-bottle_1", "tray_1", "dropper_1", "tray_1"],
  note="'next to it' = next to the previous destination, the one tray")

sec(H, "relation", "veterinary")
I("hand me the treat jar next to the scale", pick(O("treat jar"), nxt(O("scale"))),
  scene=S(b("scale_1", 0.55, 0.2), b("treat-jar_1", 0.55, -0.005), b("treat-jar_2", 0.4, -0.35)),
  out=["treat-jar_1"], note="treat-jar_1 is 2 cm from the scale, treat-jar_2 far away")

sec(H, "part", "veterinary")
I("put the vial on the top shelf of the fridge",
  put(O("vial"), on(O("shelf", part="top shelf", of=O("fridge")))),
  scene=S(b("fridge_1", 0.65, 0.2, z=0.25, graspable=False),
          b("shelf_top", 0.65, 0.2, cat="shelf", z=0.35, part_of="fridge_1", part="top shelf", graspable=False,
            receptacle=True),
          b("shelf_bottom", 0.65, 0.2, cat="shelf", z=0.15, part_of="fridge_1", part="bottom shelf",
            graspable=False, receptacle=True),
          b("vial_1", 0.35, -0.2), b("syringe_1", 0.35, 0.05)),
  out=["vial_1", "shelf_top"], note="the fridge declares two shelves; the top one")
I("pop the vial in the fridge's crisper drawer",
  put(O("vial"), in_(O("drawer", part="crisper drawer", of=O("fridge")))),
  scene=S(b("fridge_1", 0.65, 0.2, z=0.25, graspable=False),
          b("shelf_top", 0.65, 0.2, cat="shelf", z=0.35, part_of="fridge_1", part="top shelf", graspable=False,
            receptacle=True),
          b("vial_1", 0.35, -0.2)),
  out=["vial_1", "defer"], note="the fridge declares no crisper drawer: the place aborts (missing part)")

sec(H, "multiword", "veterinary")
I("pass the nail clippers", pick(O("nail clippers")),
  scene=S(b("nail-clippers_1", 0.45, 0.15), b("nail-file_1", 0.45, -0.15), b("tick-remover_1", 0.65, 0.0)),
  out=["nail-clippers_1"], note="clippers are one object (no count); the nail file is another thing")

sec(H, "attribute", "veterinary")
I("the big cone collar", pick(O("cone collar", s="large")),
  scene=S(b("cone-collar_1", 0.4, 0.25, size_attr="small", size=(0.2, 0.2, 0.1)),
          b("cone-collar_2", 0.5, -0.15, size_attr="large")),
  out=["cone-collar_2"], note="the detector states the sizes; one large")

sec(H, "comparative", "veterinary")
I("the bigger of the two water bowls", pick(O("water bowl"), af=["largest"]),
  scene=S(b("water-bowl_1", 0.45, 0.2, "silver", size=(0.22, 0.22, 0.08)), b("water-bowl_2", 0.45, -0.2, "silver")),
  out=["water-bowl_1"], note="water-bowl_1 is clearly larger")

sec(H, "frame-conflict", "veterinary")
I("grab the cat carrier on the left as you see it, from my side of the table",
  pick(O("cat carrier"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(b("cat-carrier_1", 0.55, 0.3), b("cat-carrier_2", 0.55, -0.25), user=True),
  out=["defer"], note="'as you see it' (robot) and 'from my side' (user) contradict: the frame is asked")

sec(H, "pronoun", "veterinary")
I("pick up the blue towel and drop it in the laundry basket",
  put(O("towel", "blue"), in_(O("laundry basket"))),
  scene=S(b("towel_1", 0.35, 0.2, "blue"), b("towel_2", 0.35, -0.1, "white"),
          b("laundry-basket_1", 0.72, -0.1)),
  out=["towel_1", "laundry-basket_1"], note="'it' = the held blue towel")

sec(H, "verb", "veterinary")
I("slide the treat jar onto the tray", put(O("treat jar"), on(O("tray"))),
  scene=S(b("treat-jar_1", 0.35, 0.15), b("tray_1", 0.65, -0.1), b("scale_1", 0.35, -0.3)),
  out=["treat-jar_1", "tray_1"], note="slide X onto Y = put on; the tray carries the jar")

sec(H, "verb-unsupported", "veterinary")
I("open the cage on the left and put the bowl inside", err=True,
  scene=S(b("water-bowl_1", 0.4, 0.0), b("cat-carrier_1", 0.6, 0.3)), out=["defer"],
  note="the put depends on opening the cage: the whole instruction is an error")

sec(H, "politeness", "veterinary")
I("Could you please pass me the otoscope? Thanks a lot.", pick(O("otoscope")),
  scene=S(b("otoscope_1", 0.45, 0.1), b("syringe_1", 0.4, -0.2), b("syringe_2", 0.6, -0.2)),
  out=["otoscope_1"], note="request frame and thanks consumed; one otoscope")

sec(H, "unparsed", "veterinary")
I("the syringe with the green plunger", pick(O("syringe"), un=["green plunger"]),
  scene=S(b("syringe_1", 0.45, 0.2), b("syringe_2", 0.45, -0.2)),
  out=["defer"], note="a colour of a part is reported with its noun")

sec(H, "typo", "veterinary")
I("hand me the thermometre", pick(O("thermometer")),
  scene=S(b("thermometer_1", 0.45, 0.1), b("dropper_1", 0.45, -0.2)),
  out=["thermometer_1"], note="spelling corrected; one thermometer")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "bike-workshop")
I("put the chain lube back on the shelf", put(O("chain lube"), on(O("shelf"))),
  scene=S(b("chain-lube_1", 0.35, 0.2), b("degreaser_1", 0.35, -0.15), b("shelf_1", 0.7, 0.0,
          size=(0.4, 0.3, 0.02), receptacle=True)),
  out=["chain-lube_1", "shelf_1"], note="'back' of return is consumed; one chain lube, one shelf")
I("hand me the pedal wrench", pick(O("pedal wrench")),
  scene=S(b("pedal-wrench_1", 0.5, 0.2), b("spoke-wrench_1", 0.45, -0.15), b("adjustable-wrench_1", 0.65, -0.3)),
  out=["pedal-wrench_1"], note="one pedal wrench among other wrenches")

sec(H, "unparsed", "bike-workshop")
I("grab the pump with the broken gauge", pick(O("pump"), un=["broken gauge"]),
  scene=S(b("pump_1", 0.45, 0.2), b("pump_2", 0.45, -0.2)),
  out=["defer"], note="the gauge's condition has no slot: reported")

sec(H, "plain", "veterinary")
I("Put the syringe in the kidney dish.", put(O("syringe"), in_(O("kidney dish"))),
  scene=S(b("syringe_1", 0.35, 0.15), b("vial_1", 0.35, -0.15), b("kidney-dish_1", 0.65, 0.0, receptacle=True)),
  out=["syringe_1", "kidney-dish_1"], note="one syringe; it fits the dish lengthwise (12 x 2 cm in 25 x 12 cm)")
I("Give me the clipboard, please.", pick(O("clipboard")),
  scene=S(b("clipboard_1", 0.5, 0.1), b("stethoscope_1", 0.4, -0.25)),
  out=["clipboard_1"], note="one clipboard")
