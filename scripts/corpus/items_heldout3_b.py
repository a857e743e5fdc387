"""Heldout3 split (session 4, untouched), part B: self-corrections, plurals, coordination,
relations, regions. Conventions as in items_heldout3_a.py's docstring."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

# --------------------------------------------------------------- corrections
sec(H, "correction", "surgeon-assistant")
I("Scissors. No, forceps.", pick(O("forceps")),
  scene=S(o("scissors_1", 0.45, 0.15), o("forceps_1", 0.45, -0.15, size=(0.15, 0.02, 0.01))), out=["forceps_1"],
  note="'No, forceps' retracts the scissors; bare instrument call = pick")
I("Hand me the retractor, sorry, the clamp.", pick(O("clamp")),
  scene=S(o("retractor_1", 0.45, 0.15, size=(0.2, 0.04, 0.02)), o("clamp_1", 0.45, -0.15, size=(0.15, 0.05, 0.02))),
  out=["clamp_1"], note="'sorry' marks the correction: the later phrase replaces the retracted one")

sec(H, "correction", "game-stream")
I("grab the red orb wait no the blue orb", pick(O("orb", "blue")),
  scene=S(o("orb_1", 0.45, 0.15, "red"), o("orb_2", 0.45, -0.15, "blue")), out=["orb_2"], note="self-repair: blue replaces red")
I("put it on the left pad, uh, I mean the right pad", place(HELD, on(O("pad")), af=["rightmost"]),
  scene=S(o("pad_1", 0.6, 0.2, size=(0.15, 0.15, 0.01), receptacle=True), o("pad_2", 0.6, -0.2, size=(0.15, 0.15, 0.01), receptacle=True),
          o("token_1", 0.4, 0.0, size=(0.03, 0.03, 0.01)), held="token_1", cam=False), out=["pad_2"],
  note="the held token goes on the right pad (robot frame only); the retracted 'left pad' is dropped")

sec(H, "correction", "radio-protocol")
I("Take the green drum, correction, the yellow drum, over", pick(O("drum", "yellow")),
  scene=S(o("drum_1", 0.45, 0.15, "green"), o("drum_2", 0.45, -0.15, "yellow")), out=["drum_2"],
  note="'correction' is the radio self-repair word: the later phrase replaces the earlier")

sec(H, "correction", "recipe")
I("and then we just pop the butter, actually the cream cheese, into the bowl",
  put(O("cream cheese"), in_(O("bowl"))),
  scene=S(o("butter_1", 0.4, 0.2), o("cream-cheese_1", 0.4, -0.05), o("bowl_1", 0.65, -0.2)),
  out=["cream-cheese_1", "bowl_1"], note="'actually' retracts the butter; 'pop ... into' = put in")

sec(H, "correction", "toddler-parent")
I("give her the duck, no the frog", pick(O("frog")),
  scene=S(o("duck_1", 0.45, 0.15, size=(0.08, 0.06, 0.07)), o("frog_1", 0.45, -0.15, size=(0.08, 0.06, 0.05))),
  out=["frog_1"], note="'no the frog' replaces the duck")

sec(H, "correction", "office")
I("grab the black folder, the red one I mean", pick(O("folder", "red")),
  scene=S(o("folder_1", 0.45, 0.15, "black"), o("folder_2", 0.45, -0.15, "red")), out=["folder_2"],
  note="'the red one I mean' corrects the colour")

# --------------------------------------------------------------- plurals
sec(H, "plural", "gardener")
I("put the seed packets in the basket", pick(O("seed packet", n="all")), place(HELD, in_(O("basket"))),
  scene=S(o("seed-packet_1", 0.4, 0.2, size=(0.08, 0.12, 0.01)), o("seed-packet_2", 0.4, 0.0, size=(0.08, 0.12, 0.01)),
          o("basket_1", 0.65, -0.2)),
  out=[["seed-packet_1", "seed-packet_2"], "basket_1", ["seed-packet_1", "seed-packet_2"], "basket_1"],
  note="a bare plural = all: both packets go in the basket, one pick/place pair each")
I("move both pots to the tray", pick(O("pot", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("pot_1", 0.4, 0.2), o("pot_2", 0.4, 0.0), o("pot_3", 0.4, -0.2), o("tray_1", 0.7, 0.0)),
  out=["defer"], note="'both' with three pots: the count does not fit, defer")

sec(H, "plural", "retail-shelf")
I("stack all three soup cans on the shelf", pick(O("soup can", n=3)), place(HELD, on(O("shelf"))),
  scene=S(*row("soup can", 3, x=0.4), o("shelf_1", 0.7, 0.0, size=(0.4, 0.2, 0.03), receptacle=True)),
  out=[["soup-can_1", "soup-can_2", "soup-can_3"], "shelf_1"] * 3, note="three soup cans, three pick/place pairs")
I("face the two red boxes onto the tray", pick(O("box", "red", n=2)), place(HELD, on(O("tray"))),
  note="'face ... onto' in the shelving sense = put onto")

sec(H, "plural", "craft-table")
I("put all the beads in the jar", pick(O("bead", n="all")), place(HELD, in_(O("jar"))),
  scene=S(o("bead_1", 0.4, 0.2, "red", size=(0.02, 0.02, 0.02)), o("bead_2", 0.4, 0.05, "blue", size=(0.02, 0.02, 0.02)),
          o("jar_1", 0.65, -0.2)),
  out=[["bead_1", "bead_2"], "jar_1", ["bead_1", "bead_2"], "jar_1"], note="every bead, whatever its colour")
I("grab both glue sticks", pick(O("glue stick", n=2)),
  scene=S(o("glue-stick_1", 0.45, 0.15, size=(0.03, 0.03, 0.1)), o("glue-stick_2", 0.45, -0.15, size=(0.03, 0.03, 0.1))),
  out=[["glue-stick_1", "glue-stick_2"], "defer"], note="exactly two glue sticks; one gripper: the second pick with "
  "nothing placed defers (README one-gripper rule; relabelled in session 5, the first label executed both)")

sec(H, "plural", "toddler-parent")
I("put the blocks back in the bin", pick(O("block", n="all")), place(HELD, in_(O("bin"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "blue"), o("block_3", 0.45, -0.1, "yellow"), o("bin_1", 0.7, -0.2)),
  out=[["block_1", "block_2", "block_3"], "bin_1"] * 3, note="'back' is a manner particle; all three blocks")

sec(H, "plural", "museum")
I("Transfer the two coins to the tray, carefully.", pick(O("coin", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("coin_1", 0.4, 0.1, size=(0.03, 0.03, 0.005)), o("coin_2", 0.4, -0.1, size=(0.03, 0.03, 0.005)), o("tray_1", 0.7, 0.0)),
  out=[["coin_1", "coin_2"], "tray_1", ["coin_1", "coin_2"], "tray_1"], note="two coins, two pairs")

sec(H, "plural", "game-stream")
I("yo put all the gems in the chest", pick(O("gem", n="all")), place(HELD, in_(O("chest"))),
  scene=S(o("gem_1", 0.4, 0.2, "red", size=(0.03, 0.03, 0.02)), o("gem_2", 0.4, 0.0, "green", size=(0.03, 0.03, 0.02)),
          o("chest_1", 0.7, -0.15, size=(0.25, 0.18, 0.12), receptacle=True)),
  out=[["gem_1", "gem_2"], "chest_1", ["gem_1", "gem_2"], "chest_1"], note="both gems into the chest")

# --------------------------------------------------------------- coordination
sec(H, "coordination", "office")
I("put the stapler and the tape in the drawer", put(O("stapler"), in_(O("drawer"))), put(O("tape"), in_(O("drawer"))),
  scene=S(o("stapler_1", 0.4, 0.2), o("tape_1", 0.4, 0.0), o("drawer_1", 0.65, -0.2, receptacle=True)),
  out=["stapler_1", "drawer_1", "tape_1", "drawer_1"], note="two puts into the same drawer")
I("move the mug to the coaster and the pen to the cup", put(O("mug"), on(O("coaster"))), put(O("pen"), in_(O("cup"))),
  note="'to' a support = on, 'to' a container = in")

sec(H, "coordination", "recipe")
I("now the garlic goes in the pan and the parsley on the board",
  put(O("garlic"), in_(O("pan"))), put(O("parsley"), on(O("board"))),
  scene=S(o("garlic_1", 0.4, 0.2), o("parsley_1", 0.4, 0.0), o("pan_1", 0.65, 0.2, size=(0.25, 0.25, 0.05), receptacle=True),
          o("board_1", 0.65, -0.2, size=(0.3, 0.2, 0.02), receptacle=True)),
  out=["garlic_1", "pan_1", "parsley_1", "board_1"], note="'X goes in Y' = put; gapped second clause")
I("pop the lemon in the jug, and the lime too", put(O("lemon"), in_(O("jug"))), pick(O("lime")), place(HELD, in_(DEST)),
  scene=S(o("lemon_1", 0.4, 0.2), o("lime_1", 0.4, 0.0), o("jug_1", 0.65, -0.2), o("jug_2", 0.65, 0.3)),
  out=["lemon_1", "defer"], note="the lemon is unique; two jugs: the first destination is ambiguous, grounding stops there")

sec(H, "coordination", "craft-table")
I("put the scissors on the mat and the ribbon in the box",
  put(O("scissors"), on(O("mat"))), put(O("ribbon"), in_(O("box"))),
  scene=S(o("scissors_1", 0.4, 0.2), o("ribbon_1", 0.4, 0.0), o("mat_1", 0.65, 0.2, size=(0.3, 0.2, 0.005), receptacle=True),
          o("box_1", 0.65, -0.2, receptacle=True)),
  out=["scissors_1", "mat_1", "ribbon_1", "box_1"], note="two independent puts")

sec(H, "coordination", "radio-protocol")
I("Arm one, move the red canister to the pad, then the blue canister to the pad, over",
  put(O("canister", "red"), on(O("pad"))), put(O("canister", "blue"), on(O("pad"))),
  scene=S(o("canister_1", 0.4, 0.2, "red"), o("canister_2", 0.4, 0.0, "blue"),
          o("pad_1", 0.7, -0.2, size=(0.2, 0.2, 0.01), receptacle=True)),
  out=["canister_1", "pad_1", "canister_2", "pad_1"], note="'then' sequences two puts")

sec(H, "coordination", "toddler-parent")
I("give me the spoon and the bib", pick(O("spoon")), pick(O("bib")),
  scene=S(o("spoon_1", 0.45, 0.15), o("bib_1", 0.45, -0.15, size=(0.2, 0.2, 0.01))), out=["spoon_1", "defer"],
  note="two handovers = two picks; one gripper: the second pick with nothing placed defers (README; relabelled in "
  "session 5)")

sec(H, "coordination", "museum")
I("Place the bowl on the plinth and the lid beside it.", put(O("bowl"), on(O("plinth"))),
  pick(O("lid")), place(HELD, nxt(DEST)),
  note="'beside it' right after a place = next_to the destination")

# --------------------------------------------------------------- relations
sec(H, "relation", "office")
I("grab the mug next to the laptop", pick(O("mug"), nxt(O("laptop"))),
  scene=S(o("laptop_1", 0.55, 0.2, size=(0.3, 0.22, 0.02)), o("mug_1", 0.55, 0.0), o("mug_2", 0.45, -0.35)),
  out=["mug_1"], note="mug_1 is 5 cm from the laptop's edge; mug_2 is far")
I("take the pen in the cup", pick(O("pen"), in_(O("cup"))),
  scene=S(o("cup_1", 0.5, 0.2), o("pen_1", 0.5, 0.2, z=0.1, size=(0.14, 0.01, 0.01)), o("pen_2", 0.45, -0.2, size=(0.14, 0.01, 0.01))),
  out=["pen_1"], note="pen_1 stands in the cup")
I("the note under the stapler", pick(O("note"), under(O("stapler"))),
  note="a bare referring phrase = pick; 'under' is a relation")

sec(H, "relation", "gardener")
I("pick the pot to the left of the watering can", pick(O("pot"), left(O("watering can"))),
  scene=S(o("watering-can_1", 0.5, 0.0, size=(0.2, 0.1, 0.2)), o("pot_1", 0.5, 0.25), o("pot_2", 0.5, -0.25)),
  out=["defer"], note="no cue, camera across: robot left gives pot_1, the camera's left pot_2")
I("take the glove behind the bucket", pick(O("glove"), behind(O("bucket"))),
  scene=S(o("bucket_1", 0.45, 0.0, size=(0.2, 0.2, 0.25)), o("glove_1", 0.7, 0.0, size=(0.2, 0.1, 0.03)),
          o("glove_2", 0.3, 0.3, size=(0.2, 0.1, 0.03)), cam=False),
  out=["glove_1"], note="robot frame: behind = farther from the robot than the bucket")

sec(H, "relation", "retail-shelf")
I("grab the jar between the two cans", pick(O("jar"), *between(O("can"), O("can"))),
  scene=S(o("can_1", 0.5, 0.2), o("jar_1", 0.5, 0.0), o("can_2", 0.5, -0.2), o("jar_2", 0.5, -0.4)),
  out=["jar_1"], note="jar_1 sits between the cans")
I("pull the box in front of the bottle", pick(O("box"), front(O("bottle"))),
  scene=S(o("bottle_1", 0.6, 0.0), o("box_1", 0.4, 0.0), o("box_2", 0.6, 0.3), cam=False),
  out=["box_1"], note="robot frame: in front = nearer the robot than the bottle")

sec(H, "relation", "craft-table")
I("hand me the bead next to the scissors that are on the mat",
  pick(O("bead"), nxt(O("scissors")), on(O("mat"), 0)),
  note="the relative clause qualifies the scissors (relates = 0)")
I("the ribbon on the box", pick(O("ribbon"), on(O("box"))),
  scene=S(o("box_1", 0.5, 0.2, receptacle=True), o("ribbon_1", 0.5, 0.2, z=0.17, size=(0.1, 0.03, 0.01)),
          o("ribbon_2", 0.45, -0.2, size=(0.1, 0.03, 0.01))), out=["ribbon_1"], note="ribbon_1 lies on the box")

sec(H, "relation", "surgeon-assistant")
I("Sponge from the tray.", pick(O("sponge"), on(O("tray"))),
  scene=S(o("tray_1", 0.5, 0.2), o("sponge_1", 0.5, 0.2, z=0.045), o("sponge_2", 0.45, -0.25)), out=["sponge_1"],
  note="'from Y' with Y a support = on Y; sponge_1 is on the tray")

# --------------------------------------------------------------- regions
sec(H, "region", "office")
I("put the mug on the right side of the desk", put(O("mug"), on(T("right"))),
  note="a region of the work surface: query.py's regions are table regions (relabelled in session 5)")
I("move the stapler to the back of the table", put(O("stapler"), on(T("back"))))
I("fetch the tape dispenser from the middle of the table", pick(O("tape dispenser"), on(T("center"))),
  note="'the middle of the table' is a region phrase")

sec(H, "region", "gardener")
I("set the pot in the front left corner of the table", put(O("pot"), on(T("front_left"))))
I("put the seed tray on the left side of the table", put(O("seed tray"), on(T("left"))))

sec(H, "region", "recipe")
I("and we slide the board to the front of the counter", put(O("board"), on(T("front"))),
  note="a region of the work surface is a table region (query.py; relabelled in session 5)")
I("pop the bowl in the center of the table", put(O("bowl"), on(T("center"))))

sec(H, "region", "museum")
I("Move the vase to the back right of the table, slowly.", put(O("vase"), on(T("back_right"))))
I("Take the coin from the left side of the table.", pick(O("coin"), on(T("left"))))

sec(H, "region", "game-stream")
I("omg put the orb in the back corner", put(O("orb"), on(T("back")), dun=["corner"]),
  note="'the back corner' -> region back + 'corner' reported (README)")
