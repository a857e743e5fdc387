"""Held-out split, part F: exclusion, ellipsis, other and frame conflicts filled up.

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

sec("heldout", "exclusion", "crowd")
I("any spoon except the wooden one", pick(O("spoon", ex=[X(m="wood")])),
  scene=S(o("spoon_1", 0.45, 0.13, material="wood"), o("spoon_2", 0.45, -0.13, material="metal")), out=["spoon_2"])
sec("heldout", "exclusion", "question")
I("could you grab anything but the knife?", pick(O("object", ex=[O("knife")])),
  scene=S(o("knife_1", 0.45, 0.13), o("fork_1", 0.45, -0.13)), out=["fork_1"])
sec("heldout", "exclusion", "non-native")
I("give me some fruit, no banana", pick(O("fruit", ex=[O("banana")])))
sec("heldout", "exclusion", "terse")
I("plates except red -> tray", pick(O("plate", n="all", ex=[X("red")])), place(HELD, on(O("tray"))),
  scene=S(o("plate_1", 0.4, 0.25, "red"), o("plate_2", 0.4, 0.0, "white"), o("plate_3", 0.4, -0.25, "blue"),
          o("tray_1", 0.7, 0.0, size=(0.4, 0.3, 0.03))),
  out=[["plate_2", "plate_3"], "tray_1"] * 2, note="a bare plural = all of them, minus the excluded one")
sec("heldout", "exclusion", "formal")
I("Kindly retrieve every bottle with the exception of the green ones.", pick(O("bottle", n="all", ex=[X("green")])))

sec("heldout", "ellipsis", "caregiver")
I("set the plate on the tray and the fork to the left of it", put(O("plate"), on(O("tray"))), pick(O("fork")),
  place(HELD, left(DEST)),
  scene=S(o("plate_1", 0.35, 0.25), o("fork_1", 0.35, -0.2), o("tray_1", 0.65, 0.0, size=(0.4, 0.3, 0.03)), cam=False),
  out=["plate_1", "tray_1", "fork_1", ["tray_1", "plate_1"]], note="'it' = the tray or the plate now on it")
sec("heldout", "ellipsis", "child")
I("put the duck in the box and the frog in there too", put(O("duck"), in_(O("box"))), pick(O("frog")),
  place(HELD, in_(DEST)),
  scene=S(o("duck_1", 0.35, 0.2, "yellow"), o("frog_1", 0.35, -0.1, "green"), o("box_1", 0.65, 0.0, size=(0.25, 0.25, 0.12))),
  out=["duck_1", "box_1", "frog_1", "box_1"], note="'in there too' = the same destination")

sec("heldout", "frame-conflict", "non-native")
I("take the glass on the left of me, but on the left of robot also", pick(O("glass"), af=["leftmost"],
                                                                         conflict=["user", "robot"]),
  scene=S(*row("glass", 2)), out=["defer"], note="the two lefts are opposite sides here")

sec("heldout", "other", "manual")
I("Place one screw in the tray, then the other screw in the box.", put(O("screw"), in_(O("tray"))),
  put(O("screw", other=True), in_(O("box"))),
  scene=S(o("screw_1", 0.35, 0.2, size=(0.02, 0.02, 0.04)), o("screw_2", 0.35, 0.0, size=(0.02, 0.02, 0.04)),
          o("tray_1", 0.65, 0.2), o("box_1", 0.65, -0.2, size=(0.15, 0.15, 0.08))), out=["defer"],
  note="'one screw' = either: the program cannot say so; grounding asks")

sec("heldout", "verb", "typed")
I("nab the marker", pick(O("marker")),
  scene=S(o("marker_1", 0.45, 0.13), o("pen_1", 0.45, -0.13, size=(0.14, 0.02, 0.02))), out=["marker_1"])
