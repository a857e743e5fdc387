"""Heldout3 split (session 4, untouched), part F: anchors with their own attributes,
coloured ranks, corrections and parts, where a dropped word picks the wrong object.
Conventions as in items_heldout3_a.py's docstring."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

sec(H, "superlative", "craft-table")
I("grab the bead closest to the red spool", pick(O("bead"), closest(O("spool", "red"))),
  scene=S(o("spool_1", 0.5, 0.3, "red"), o("spool_2", 0.5, -0.3, "white"),
          o("bead_1", 0.5, 0.18, size=(0.02, 0.02, 0.02)), o("bead_2", 0.5, -0.2, size=(0.02, 0.02, 0.02))),
  out=["bead_1"], note="the anchor's colour matters: closest to the white spool would be bead_2")
sec(H, "superlative", "office")
I("take the mug farthest from the black lamp", pick(O("mug"), farthest(O("lamp", "black"))),
  scene=S(o("lamp_1", 0.6, 0.3, "black"), o("lamp_2", 0.6, -0.3, "white"), o("mug_1", 0.45, 0.2), o("mug_2", 0.45, -0.2)),
  out=["mug_2"], note="farthest from the black lamp is mug_2; from the white lamp it would be mug_1")

sec(H, "ordinal", "game-stream")
I("yo grab the third purple gem from the right", pick(O("gem", "purple"), af=[("rightmost", 3)]),
  scene=S(*row("gem", 5, dy=-0.1, colors=["purple", "purple", "yellow", "purple", "purple"], size=(0.03, 0.03, 0.02)),
          cam=False), out=["gem_2"], note="purple gems from the robot's right: 5, 4, 2; the third gem overall is yellow")
sec(H, "ordinal", "office")
I("the second white mug from your right", pick(O("mug", "white"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("mug", 4, colors=["white", "white", "black", "white"])), out=["mug_2"],
  note="white mugs from the robot's right: 4, 2, 1")

sec(H, "negation", "craft-table")
I("take the glue stick that's not next to the scissors", pick(O("glue stick"), nxt(O("scissors"), neg=True)),
  scene=S(o("scissors_1", 0.5, 0.2), o("glue-stick_1", 0.5, 0.08, size=(0.03, 0.03, 0.1)),
          o("glue-stick_2", 0.45, -0.3, size=(0.03, 0.03, 0.1))), out=["glue-stick_2"],
  note="glue-stick_1 lies beside the scissors; the negated anchor leaves glue-stick_2")
sec(H, "negation", "museum")
I("Take the vase, not the one on the pedestal.", pick(O("vase"), on(O("pedestal"), neg=True)),
  scene=S(o("pedestal_1", 0.55, 0.2, size=(0.15, 0.15, 0.3), receptacle=True, graspable=False),
          o("vase_1", 0.55, 0.2, z=0.34), o("vase_2", 0.45, -0.2)), out=["vase_2"],
  note="'not the one on the pedestal' negates the on anchor")

sec(H, "correction", "museum")
I("Take the cup, I beg your pardon, the saucer.", pick(O("saucer")),
  scene=S(o("cup_1", 0.45, 0.15), o("saucer_1", 0.45, -0.15, size=(0.14, 0.14, 0.02))), out=["saucer_1"],
  note="'I beg your pardon' marks the correction: the saucer replaces the cup")
sec(H, "correction", "gardener")
I("grab the rake, no hang on, the hoe", pick(O("hoe")),
  scene=S(o("rake_1", 0.45, 0.15, size=(0.4, 0.1, 0.03)), o("hoe_1", 0.45, -0.15, size=(0.4, 0.08, 0.03))), out=["hoe_1"],
  note="'no hang on' retracts the rake")
sec(H, "correction", "craft-table")
I("put the bead in the red tin, sorry, the blue tin", put(O("bead"), in_(O("tin", "blue"))),
  scene=S(o("bead_1", 0.4, 0.0, size=(0.02, 0.02, 0.02)), o("tin_1", 0.65, 0.2, "red"), o("tin_2", 0.65, -0.2, "blue")),
  out=["bead_1", "tin_2"], note="the destination is corrected: the blue tin")

sec(H, "part", "retail-shelf")
unit = [o("shelving-unit_1", 0.65, 0.0, cat="shelving unit", size=(0.5, 0.3, 0.6), graspable=False),
        o("shelf_1", 0.65, 0.0, part="top shelf", part_of="shelving-unit_1", z=0.55, graspable=False, receptacle=True),
        o("shelf_2", 0.65, 0.0, part="middle shelf", part_of="shelving-unit_1", z=0.3, graspable=False, receptacle=True),
        o("shelf_3", 0.65, 0.0, part="bottom shelf", part_of="shelving-unit_1", z=0.05, graspable=False, receptacle=True)]
I("put the cereal box on the middle shelf", put(O("cereal box"), on(O("shelf", part="middle shelf"))),
  scene=S(o("cereal-box_1", 0.35, 0.2, size=(0.1, 0.06, 0.25)), *unit), out=["cereal-box_1", "shelf_2"],
  note="middle shelf = shelf_2 by its part label (not an anchor-free middle)")
I("move the jar to the top shelf of the shelving unit",
  put(O("jar"), on(O("shelf", part="top shelf", of=O("shelving unit")))),
  scene=S(o("jar_1", 0.35, -0.2), *unit), out=["jar_1", "shelf_1"], note="top shelf = shelf_1")

sec(H, "attribute", "surgeon-assistant")
I("Large retractor.", pick(O("retractor", s="large")),
  scene=S(o("retractor_1", 0.45, 0.15, size_attr="small"), o("retractor_2", 0.45, -0.15, size_attr="large")),
  out=["retractor_2"], note="bare call with a size word the detector states")
sec(H, "attribute", "recipe")
I("now grab the red onion", pick(O("onion", "red")),
  scene=S(o("onion_1", 0.45, 0.15, "white"), o("onion_2", 0.45, -0.15, "red")), out=["onion_2"], note="one red onion")

sec(H, "relation", "gardener")
I("take the pot on the tray next to the bench", pick(O("pot"), on(O("tray")), nxt(O("bench"), 0)),
  note="the relative phrase qualifies the tray (relates = 0)")
sec(H, "exclusion", "surgeon-assistant")
I("Any clamp except the curved one.", pick(O("clamp"), un=["curved"]),
  scene=S(o("clamp_1", 0.45, 0.15), o("clamp_2", 0.45, -0.15)), out=["defer"],
  note="'curved' (shape) has no key, so the exclusion cannot be carried: reported")
sec(H, "plural", "radio-protocol")
I("Arm two, move both drums to the pad, over", pick(O("drum", n=2)), place(HELD, on(O("pad"))),
  scene=S(o("drum_1", 0.4, 0.2), o("drum_2", 0.4, -0.05), o("pad_1", 0.7, -0.2, size=(0.2, 0.2, 0.01), receptacle=True)),
  out=[["drum_1", "drum_2"], "pad_1", ["drum_1", "drum_2"], "pad_1"], note="exactly two drums")
sec(H, "multiword", "toddler-parent")
I("give her the board book", pick(O("board book")),
  scene=S(o("board-book_1", 0.45, 0.15, size=(0.15, 0.15, 0.03)), o("board_1", 0.45, -0.15, size=(0.3, 0.2, 0.02))),
  out=["board-book_1"], note="a board book is a book, not a board")
sec(H, "middle", "recipe")
I("and we take the middle ramekin", pick(O("ramekin"), af=["middle"]),
  scene=S(*row("ramekin", 3)), out=["ramekin_2"], note="three in a row: the middle one in every frame")
