"""heldout9, part C (author F14, ids 001-099 of each class, after parts A and B): voices
``print-shop`` (a print and copy shop: toner cartridges, reams of paper, envelopes, proof
sheets, letterhead, poster tubes, staplers, ink tins, rubber stamps, ink pads, a printer
with paper trays, a flat file with drawers) and ``picnic`` (a picnic on an outdoor table:
a blanket, a picnic basket, a cooler, thermoses, sandwiches, fruit, plates, cups, napkins,
a frisbee, sunscreen). Same rules and conventions as part A (its docstring).
"""

from build import I, sec
from kit import *

from items_heldout9_a import H, SZ, ob, rec, inside, ontop, table, held

SZ.update({
    # print-shop
    "toner cartridge": (0.35, 0.1, 0.1), "ink tin": (0.08, 0.08, 0.05), "stapler": (0.15, 0.04, 0.06),
    "business card box": (0.1, 0.06, 0.04), "envelope box": (0.25, 0.12, 0.06), "rubber stamp": (0.06, 0.03, 0.07),
    "ink pad": (0.1, 0.07, 0.01), "envelope": (0.22, 0.11, 0.005), "paper ream": (0.3, 0.21, 0.05),
    "printer": (0.45, 0.4, 0.3), "tray": (0.3, 0.22, 0.03), "letterhead": (0.3, 0.21, 0.005),
    "flat file": (0.4, 0.5, 0.3), "proof sheet": (0.3, 0.21, 0.005), "poster tube": (0.08, 0.6, 0.08),
    "binder clip": (0.03, 0.03, 0.02), "notebook": (0.21, 0.15, 0.02), "folder": (0.31, 0.23, 0.01),
    "shelf": (0.5, 0.22, 0.03), "pen": (0.14, 0.01, 0.01), "bone folder": (0.2, 0.03, 0.01), "box": (0.25, 0.2, 0.15),
    # picnic
    "thermos": (0.08, 0.08, 0.25), "cup": (0.08, 0.08, 0.1), "picnic basket": (0.4, 0.28, 0.22),
    "pear": (0.07, 0.07, 0.1), "frisbee": (0.25, 0.25, 0.02), "blanket": (0.6, 0.5, 0.01), "ball": (0.2, 0.2, 0.2),
    "sunscreen": (0.05, 0.05, 0.15), "juice box": (0.06, 0.04, 0.1), "cooler": (0.4, 0.3, 0.3),
    "plate": (0.2, 0.2, 0.02), "cheese": (0.1, 0.08, 0.05), "hummus": (0.1, 0.1, 0.06), "napkin": (0.15, 0.15, 0.01),
    "apple": (0.08, 0.08, 0.08), "peach": (0.07, 0.07, 0.07), "bowl": (0.18, 0.18, 0.08), "lemonade": (0.08, 0.08, 0.25),
    "sandwich": (0.12, 0.1, 0.04), "spoon": (0.15, 0.03, 0.02), "banana": (0.18, 0.05, 0.04),
    "basket": (0.35, 0.25, 0.15), "cake": (0.2, 0.2, 0.1), "knife": (0.2, 0.03, 0.02),
    "cutting board": (0.3, 0.2, 0.02),
})

# ============================================================================ print-shop

sec(H, "plain", "print-shop")
I("Grab the toner cartridge.",
  pick(O("toner cartridge")),
  scene=S(ob("toner-cartridge_1", 0.45, 0.2), ob("ink-tin_1", 0.45, -0.1), ob("ink-tin_2", 0.45, -0.3)),
  out=["toner-cartridge_1"],
  note="one toner cartridge beside two ink tins")
I("Put the stapler on the shelf, please.",
  put(O("stapler"), on(O("shelf"))),
  scene=S(ob("stapler_1", 0.35, 0.2), ob("ink-tin_1", 0.35, -0.1), rec("shelf_1", 0.68, 0.0)),
  out=["stapler_1", "shelf_1"],
  note="one stapler, one shelf")
I("Could you hand me the box of business cards?",
  pick(O("business card box")),
  scene=S(ob("business-card-box_1", 0.45, 0.2), ob("envelope-box_1", 0.45, -0.15)),
  out=["business-card-box_1"],
  note="'the box of business cards' = business card box; the envelope box is another box")
_pad = rec("ink-pad_1", 0.65, 0.1, cat="ink pad")
I("Put the rubber stamp on the ink pad.",
  put(O("rubber stamp"), on(O("ink pad"))),
  scene=S(ob("rubber-stamp_1", 0.35, 0.2), _pad, ob("stapler_1", 0.4, -0.2)),
  out=["rubber-stamp_1", "ink-pad_1"],
  note="one stamp and one ink pad; the pad's top holds the stamp's footprint")

sec(H, "ordinal", "print-shop")
I("Take the 4th envelope from the left.",
  pick(O("envelope"), af=[("leftmost", 4)]),
  scene=S(*[ob(f"envelope_{i + 1}", 0.5, round(0.36 - 0.18 * i, 3)) for i in range(5)]),
  out=["defer"],
  note="five envelopes in a row and the external camera across the table: fourth from the robot's left is "
       "envelope_4, fourth from the camera's left is envelope_2; no cue: frames disagree, defer")
I("Grab the second ream of paper from the front.",
  pick(O("paper ream"), af=[("frontmost", 2)]),
  scene=S(*col("paper ream", 3, y=0.05, x0=0.3, dx=0.25, size=(0.21, 0.3, 0.05)), cam=False),
  out=["paper-ream_2"],
  note="three reams in a column, robot frame only: the second nearest the robot is paper-ream_2; "
       "'a ream of paper' = paper ream")

sec(H, "part", "print-shop")
_pr = ob("printer_1", 0.65, 0.15, graspable=False)
_tt = ob("tray_top", 0.65, 0.15, cat="tray", z=0.27, size=(0.32, 0.3, 0.04), part_of="printer_1", part="top tray",
         graspable=False, receptacle=True)
_tb = ob("tray_bottom", 0.65, 0.15, cat="tray", z=0.08, size=(0.32, 0.3, 0.04), part_of="printer_1",
         part="bottom tray", graspable=False, receptacle=True)
I("Put the letterhead in the top tray of the printer.",
  put(O("letterhead"), in_(O("tray", part="top tray", of=O("printer")))),
  scene=S(_pr, _tt, _tb, ob("letterhead_1", 0.35, -0.2)),
  out=["letterhead_1", "tray_top"],
  note="the printer declares a top and a bottom tray; the letterhead's 21 cm side fits the 30 cm tray")
_ff = ob("flat-file_1", 0.65, 0.1, graspable=False)
_ft = ob("drawer_top", 0.65, 0.1, cat="drawer", z=0.24, size=(0.36, 0.46, 0.08), part_of="flat-file_1",
         part="top drawer", graspable=False, receptacle=True)
_fb = ob("drawer_bottom", 0.65, 0.1, cat="drawer", z=0.07, size=(0.36, 0.46, 0.08), part_of="flat-file_1",
         part="bottom drawer", graspable=False, receptacle=True)
I("Grab the proof sheet out of the bottom drawer.",
  pick(O("proof sheet"), in_(O("drawer", part="bottom drawer"))),
  scene=S(_ff, _ft, _fb, inside("proof-sheet_1", _fb), ob("proof-sheet_2", 0.3, -0.25)),
  out=["proof-sheet_1"],
  note="two proof sheets: one in the flat file's bottom drawer (a declared part), one on the table")

sec(H, "region", "print-shop")
I("Take the poster tube from the back of the table.",
  pick(O("poster tube"), on(T("back"))),
  scene=S(table(), ob("poster-tube_1", 0.85, 0.0), ob("poster-tube_2", 0.3, 0.0), cam=False),
  out=["poster-tube_1"],
  note="robot frame only: the back half of the table is far from the robot, where poster-tube_1 lies")

sec(H, "relation", "print-shop")
_nb = rec("notebook_1", 0.55, 0.2, cat="notebook")
I("Grab the binder clip on the notebook.",
  pick(O("binder clip"), on(O("notebook"))),
  scene=S(_nb, ontop("binder-clip_1", _nb), ob("binder-clip_2", 0.45, -0.2)),
  out=["binder-clip_1"],
  note="one binder clip lies on the notebook, the other on the table")

sec(H, "comparative", "print-shop")
I("Hand me the ink tin that's bigger than the stapler.",
  pick(O("ink tin"), A("larger_than", O("stapler"))),
  scene=S(ob("ink-tin_1", 0.4, 0.25, size=(0.2, 0.2, 0.12)), ob("ink-tin_2", 0.4, -0.05, size=(0.04, 0.04, 0.02)),
          ob("stapler_1", 0.4, -0.3)),
  out=["ink-tin_1"],
  note="ink-tin_1 is far bigger than the stapler, ink-tin_2 far smaller")

sec(H, "cue-scope", "print-shop")
I("From your side, the envelope on the right goes on the tray on the left.",
  put(O("envelope"), on(O("tray")), af=["rightmost"], daf=["leftmost"], cue="robot"),
  scene=S(ob("envelope_1", 0.38, 0.2), ob("envelope_2", 0.38, -0.2), rec("tray_1", 0.7, 0.25),
          rec("tray_2", 0.7, -0.25)),
  out=["envelope_2", "tray_1"],
  note="'from your side' = the robot's view for both steps: its right is -y (envelope_2), its left +y (tray_1)")

sec(H, "frame-conflict", "print-shop")
I("Grab the left stapler, from the camera's view and from yours.",
  pick(O("stapler"), af=["leftmost"], conflict=("camera", "robot")),
  scene=S(ob("stapler_1", 0.45, 0.2), ob("stapler_2", 0.45, -0.15)),
  out=["defer"],
  note="two viewers named for one side, and their lefts disagree: clarify the view")

sec(H, "correction", "print-shop")
I("Pass me the blue folder, wait no, the green folder.",
  pick(O("folder", "green")),
  scene=S(ob("folder_1", 0.45, 0.22, "blue"), ob("folder_2", 0.45, -0.15, "green")),
  out=["folder_2"],
  note="'wait no' retracts the blue folder: the green one")

sec(H, "coordination", "print-shop")
I("Put the ink pad and the rubber stamp in the box.",
  put(O("ink pad"), in_(O("box"))), put(O("rubber stamp"), in_(O("box"))),
  scene=S(ob("ink-pad_1", 0.35, 0.25), ob("rubber-stamp_1", 0.35, 0.05), rec("box_1", 0.7, -0.1)),
  out=["ink-pad_1", "box_1", "rubber-stamp_1", "box_1"],
  note="both into the one box")

sec(H, "ellipsis", "print-shop")
I("Put the proof sheet on the tray and the letterhead next to it.",
  put(O("proof sheet"), on(O("tray"))), put(O("letterhead"), nxt(DEST)),
  scene=S(ob("proof-sheet_1", 0.35, 0.25), ob("letterhead_1", 0.35, -0.05), rec("tray_1", 0.7, -0.1,
          size=(0.35, 0.26, 0.03))),
  out=["proof-sheet_1", "tray_1", "letterhead_1", "tray_1"],
  note="'next to it' = beside the tray the proof sheet went to")

sec(H, "negation", "print-shop")
_sh = rec("shelf_1", 0.65, 0.15)
I("Grab the folder that's not on the shelf.",
  pick(O("folder"), on(O("shelf"), neg=True)),
  scene=S(_sh, ontop("folder_1", _sh, size=(0.31, 0.2, 0.01)), ob("folder_2", 0.35, -0.2)),
  out=["folder_2"],
  note="one folder lies on the shelf, the other on the table: the one not on the shelf")

sec(H, "middle", "print-shop")
I("Pass me the middle stapler.",
  pick(O("stapler"), af=["middle"]),
  scene=S(ob("stapler_1", 0.5, 0.25), ob("stapler_2", 0.5, 0.0), ob("stapler_3", 0.5, -0.25)),
  out=["stapler_2"],
  note="three staplers in a row: the middle one in every frame")

sec(H, "pronoun", "print-shop")
I("Pick the red pen up and put it in the cup.",
  put(O("pen", "red"), in_(O("cup"))),
  scene=S(ob("pen_1", 0.35, 0.2, "red"), ob("pen_2", 0.35, -0.05, "black"), rec("cup_1", 0.65, -0.15)),
  out=["pen_1", "cup_1"],
  note="'it' is the red pen just picked")

sec(H, "unparsed", "print-shop")
I("Grab the envelope with the address written on it.",
  pick(O("envelope"), un=["address written on it"]),
  scene=S(ob("envelope_1", 0.45, 0.2), ob("envelope_2", 0.45, -0.15)),
  out=["defer"],
  note="what is written on an envelope is nothing the program can carry: reported, the pick defers")

sec(H, "verb-unsupported", "print-shop")
I("Staple these two proofs together.", err=True,
  note="stapling is no pick or place: an error")

sec(H, "multiword", "print-shop")
I("Hand me the bone folder.",
  pick(O("bone folder")),
  scene=S(ob("bone-folder_1", 0.45, 0.25), ob("folder_1", 0.45, 0.0, "blue"), ob("folder_2", 0.45, -0.3, "red")),
  out=["bone-folder_1"],
  note="a bone folder is a creasing tool, not a folder: the one bone folder")

sec(H, "typo", "print-shop")
I("put the toner catridge in the box",
  put(O("toner cartridge"), in_(O("box"))),
  scene=S(ob("toner-cartridge_1", 0.35, 0.2), ob("ink-tin_1", 0.35, -0.15), rec("box_1", 0.7, 0.0,
          size=(0.4, 0.25, 0.2))),
  out=["toner-cartridge_1", "box_1"],
  note="'catridge' = cartridge (a typo); its 10 cm side fits the 25 cm box")

# ============================================================================ picnic

sec(H, "plain", "picnic")
I("Pass me the thermos.",
  pick(O("thermos")),
  scene=S(ob("thermos_1", 0.45, 0.2), ob("thermos_2", 0.45, -0.1), ob("cup_1", 0.6, -0.3)),
  out=["defer"],
  note="two thermoses that look alike and nothing tells them apart: ask")
I("Put the apple in the picnic basket.",
  put(O("apple"), in_(O("picnic basket"))),
  scene=S(ob("apple_1", 0.35, 0.2), ob("pear_1", 0.35, -0.05), rec("picnic-basket_1", 0.7, 0.0)),
  out=["apple_1", "picnic-basket_1"],
  note="one apple (the pear is other fruit), one picnic basket")
I("Can you put the frisbee on the blanket?",
  put(O("frisbee"), on(O("blanket"))),
  scene=S(ob("frisbee_1", 0.2, 0.35), ob("ball_1", 0.2, -0.35), rec("blanket_1", 0.65, 0.0)),
  out=["frisbee_1", "blanket_1"],
  note="one frisbee, one blanket")
I("grab the sunscreen please",
  pick(O("sunscreen")),
  scene=S(ob("sunscreen_1", 0.45, 0.2), ob("juice-box_1", 0.45, -0.15)),
  out=["sunscreen_1"],
  note="one sunscreen bottle")
I("Put the juice box in the cooler.",
  put(O("juice box"), in_(O("cooler"))),
  scene=S(ob("juice-box_1", 0.35, 0.25), ob("sunscreen_1", 0.35, 0.05), rec("cooler_1", 0.7, -0.1)),
  out=["juice-box_1", "cooler_1"],
  note="one juice box, one cooler")

sec(H, "plural", "picnic")
I("Put both plates on the blanket.",
  put(O("plate", n=2), on(O("blanket"))),
  scene=S(ob("plate_1", 0.3, 0.25), ob("plate_2", 0.3, -0.05), rec("blanket_1", 0.72, 0.0)),
  out=[["plate_1", "plate_2"], "blanket_1"] * 2,
  note="exactly two plates: each onto the blanket")

sec(H, "coordination", "picnic")
I("Cheese and hummus into the cooler, ta.",
  put(O("cheese"), in_(O("cooler"))), put(O("hummus"), in_(O("cooler"))),
  scene=S(ob("cheese_1", 0.35, 0.25), ob("hummus_1", 0.35, 0.05), rec("cooler_1", 0.7, -0.1)),
  out=["cheese_1", "cooler_1", "hummus_1", "cooler_1"],
  note="both into the one cooler")

sec(H, "other", "picnic")
I("Take the green napkin, then hand me the other napkin.",
  pick(O("napkin", "green")), pick(O("napkin", other=True)),
  scene=S(ob("napkin_1", 0.45, 0.2, "green"), ob("napkin_2", 0.45, -0.15, "white")),
  out=["napkin_1", "defer"],
  note="the green napkin first; the other one is a second pick with nothing placed (one gripper): it waits")

sec(H, "superlative", "picnic")
I("Pass me the biggest apple.",
  pick(O("apple"), af=["largest"]),
  scene=S(ob("apple_1", 0.45, 0.2, size=(0.07, 0.07, 0.07)), ob("apple_2", 0.45, 0.0, size=(0.1, 0.1, 0.1)),
          ob("apple_3", 0.45, -0.2, size=(0.06, 0.06, 0.06))),
  out=["apple_2"],
  note="three apples of clearly different sizes: apple_2 is the biggest")

sec(H, "exclusion", "picnic")
I("Put all the cups except the yellow one on the tray.",
  put(O("cup", n="all", ex=[X("yellow")]), on(O("tray"))),
  scene=S(ob("cup_1", 0.35, 0.3, "red"), ob("cup_2", 0.35, 0.15, "blue"), ob("cup_3", 0.35, 0.0, "yellow"),
          rec("tray_1", 0.7, -0.15)),
  out=[["cup_1", "cup_2"], "tray_1"] * 2,
  note="all cups but the yellow one: the red and the blue cup, one pair each")

sec(H, "correction", "picnic")
I("Hand me the red thermos, sorry, the blue one.",
  pick(O("thermos", "blue")),
  scene=S(ob("thermos_1", 0.45, 0.2, "red"), ob("thermos_2", 0.45, -0.15, "blue")),
  out=["thermos_2"],
  note="'sorry' retracts red: the blue thermos")

sec(H, "politeness", "picnic")
I("Would you be a sweetheart and pop the peach in the bowl?",
  put(O("peach"), in_(O("bowl"))),
  scene=S(ob("peach_1", 0.35, 0.2), ob("apple_1", 0.35, -0.1), rec("bowl_1", 0.68, 0.0)),
  out=["peach_1", "bowl_1"],
  note="a request frame around a put: one peach, one bowl")

sec(H, "pronoun", "picnic")
I("The lemonade, can you put it in the cooler?",
  put(O("lemonade"), in_(O("cooler"))),
  scene=S(ob("lemonade_1", 0.35, 0.2), ob("thermos_1", 0.35, -0.1), rec("cooler_1", 0.7, 0.0)),
  out=["lemonade_1", "cooler_1"],
  note="the fronted phrase names what 'it' is: the lemonade")

sec(H, "verb", "picnic")
I("Toss me the frisbee, will ya?",
  pick(O("frisbee")),
  scene=S(ob("frisbee_1", 0.45, 0.2), ob("ball_1", 0.45, -0.2)),
  out=["frisbee_1"],
  note="'toss me X' = hand me X: a pick")

sec(H, "verb-unsupported", "picnic")
I("Pour me some tea from the thermos.", err=True,
  note="pouring is no pick or place: an error")

sec(H, "unparsed", "picnic")
I("Grab the sandwich with the crusts cut off.",
  pick(O("sandwich"), un=["crusts cut off"]),
  scene=S(ob("sandwich_1", 0.45, 0.2), ob("sandwich_2", 0.45, -0.15)),
  out=["defer"],
  note="how a sandwich was cut is nothing the program can carry: reported, the pick defers")

I("pass me the half-eaten sandwich",
  pick(O("sandwich"), un=["half-eaten"]),
  scene=S(ob("sandwich_1", 0.45, 0.2), ob("sandwich_2", 0.45, -0.15)),
  out=["defer"],
  note="'half-eaten' is a condition with no attribute key: reported, defer")

sec(H, "attribute", "picnic")
I("Pass me the wooden spoon.",
  pick(O("spoon", m="wood")),
  scene=S(ob("spoon_1", 0.45, 0.2, material="wood"), ob("spoon_2", 0.45, -0.15, material="metal")),
  out=["spoon_1"],
  note="two spoons, wooden and metal: the wooden one")

sec(H, "ellipsis", "picnic")
I("Put the banana in the basket and the pear as well.",
  put(O("banana"), in_(O("basket"))), put(O("pear"), in_(DEST)),
  scene=S(ob("banana_1", 0.35, 0.25), ob("pear_1", 0.35, 0.05), rec("basket_1", 0.7, -0.1)),
  out=["banana_1", "basket_1", "pear_1", "basket_1"],
  note="'the pear as well' goes into the same basket")

sec(H, "region", "picnic")
I("Put the cake at the front of the table.",
  put(O("cake"), on(T("front"))),
  scene=S(table(), ob("cake_1", 0.75, 0.3), ob("cooler_1", 0.75, -0.3), cam=False),
  out=["cake_1", "table_1"],
  note="robot frame only: the front half of the table is nearer the robot")

sec(H, "relation", "picnic")
_pl = rec("plate_1", 0.6, 0.2)
I("Grab the cup on the plate.",
  pick(O("cup"), on(O("plate"))),
  scene=S(_pl, ontop("cup_1", _pl), ob("cup_2", 0.4, -0.2)),
  out=["cup_1"],
  note="one cup stands on the plate, the other on the table")

sec(H, "comparative", "picnic")
I("Pass me the smaller of the two thermoses.",
  pick(O("thermos"), af=["smallest"]),
  scene=S(ob("thermos_1", 0.45, 0.2, size=(0.1, 0.1, 0.3)), ob("thermos_2", 0.45, -0.15, size=(0.07, 0.07, 0.18))),
  out=["thermos_2"],
  note="thermos_2 is clearly the smaller one")

sec(H, "negation", "picnic")
_cb = rec("cutting-board_1", 0.6, 0.2, cat="cutting board")
I("Take the knife that isn't on the cutting board.",
  pick(O("knife"), on(O("cutting board"), neg=True)),
  scene=S(_cb, ontop("knife_1", _cb), ob("knife_2", 0.4, -0.2)),
  out=["knife_2"],
  note="one knife lies on the cutting board, the other on the table: the one not on it")

sec(H, "typo", "picnic")
I("put the sandwhich on the plate",
  put(O("sandwich"), on(O("plate"))),
  scene=S(ob("sandwich_1", 0.35, 0.2), ob("juice-box_1", 0.35, -0.1), rec("plate_1", 0.68, 0.0)),
  out=["sandwich_1", "plate_1"],
  note="'sandwhich' = sandwich (a typo)")
