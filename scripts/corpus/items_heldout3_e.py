"""Heldout3 split (session 4, untouched), part E: more unparsed modifiers and deferring
distractor scenes across the new voices. Conventions as in items_heldout3_a.py's docstring."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

sec(H, "unparsed", "surgeon-assistant")
I("Retractor, the one with the long blade.", pick(O("retractor"), un=["long blade"]),
  scene=S(o("retractor_1", 0.45, 0.15, size=(0.2, 0.04, 0.02)), o("retractor_2", 0.45, -0.15, size=(0.25, 0.04, 0.02))),
  out=["defer"], note="a part's length has no slot: reported, never executes")
I("Needle holder, tip down.", pick(O("needle holder"), un=["tip down"]),
  scene=S(o("needle-holder_1", 0.45, 0.0, size=(0.15, 0.02, 0.01))), out=["defer"], note="an orientation is reported")
sec(H, "unparsed", "office")
I("grab the charger that's still plugged in", pick(O("charger"), un=["still plugged in"]),
  scene=S(o("charger_1", 0.45, 0.15), o("charger_2", 0.45, -0.15)), out=["defer"], note="a connection state has no slot")
I("hand me the notebook with the torn cover", pick(O("notebook"), un=["torn cover"]),
  scene=S(o("notebook_1", 0.45, 0.15), o("notebook_2", 0.45, -0.15)), out=["defer"], note="a part's condition is reported")
sec(H, "unparsed", "museum")
I("Take the bowl with the gilded rim to the tray.", put(O("bowl"), on(O("tray")), un=["gilded rim"]),
  scene=S(o("bowl_1", 0.4, 0.2), o("tray_1", 0.7, -0.1)), out=["defer"],
  note="even with one bowl, the unparsed 'gilded rim' keeps it from executing")
I("Lift the manuscript by its edges.", pick(O("manuscript"), un=["edges"]),
  scene=S(o("manuscript_1", 0.45, 0.0, size=(0.25, 0.18, 0.02))), out=["defer"],
  note="a grasp region the program cannot carry: 'by its edges' -> 'edges' (its is a function word)")
sec(H, "unparsed", "craft-table")
I("pass me the scissors with the orange handles", pick(O("scissors"), un=["orange handles"]),
  scene=S(o("scissors_1", 0.45, 0.15, "orange"), o("scissors_2", 0.45, -0.15, "black")), out=["defer"],
  note="the colour describes a part (handles), not the object: reported with its noun")
I("grab the bead jar that's half full", pick(O("bead jar"), un=["half full"]),
  scene=S(o("bead-jar_1", 0.45, 0.15), o("bead-jar_2", 0.45, -0.15)), out=["defer"], note="a fill level is reported")
sec(H, "unparsed", "recipe")
I("now we take the pan that's still warm", pick(O("pan"), un=["still warm"]),
  scene=S(o("pan_1", 0.45, 0.0, size=(0.25, 0.25, 0.05))), out=["defer"], note="temperature has no key")
sec(H, "unparsed", "gardener")
I("take the seed tray with the sprouts coming up", pick(O("seed tray"), un=["sprouts coming up"]),
  scene=S(o("seed-tray_1", 0.45, 0.15, size=(0.2, 0.15, 0.05)), o("seed-tray_2", 0.45, -0.15, size=(0.2, 0.15, 0.05))),
  out=["defer"], note="contents are reported")
sec(H, "unparsed", "radio-protocol")
I("Arm one, take the canister marked alpha, over", pick(O("canister"), un=["marked alpha"]),
  scene=S(o("canister_1", 0.45, 0.15), o("canister_2", 0.45, -0.15)), out=["defer"], note="a label text has no slot")
sec(H, "unparsed", "toddler-parent")
I("give him the truck that makes the noise", pick(O("truck"), un=["makes the noise"]),
  scene=S(o("truck_1", 0.45, 0.15), o("truck_2", 0.45, -0.15)), out=["defer"], note="a function is reported")

sec(H, "ordinal", "surgeon-assistant")
I("Second retractor from the left.", pick(O("retractor"), af=[("leftmost", 2)]),
  scene=S(*row("retractor", 4, dy=-0.1, size=(0.2, 0.04, 0.02))), out=["defer"],
  note="no cue, camera across: robot retractor_2, camera retractor_3")
sec(H, "negation", "game-stream")
I("grab the sword not the wooden one lol", pick(O("sword", ex=[X(m="wood")])),
  scene=S(o("sword_1", 0.45, 0.15, material="wood", size=(0.3, 0.04, 0.02)), o("sword_2", 0.45, -0.15, material="metal", size=(0.3, 0.04, 0.02))),
  out=["sword_2"], note="the wooden sword is excluded")
sec(H, "relation", "recipe")
I("grab the spatula next to the stove", pick(O("spatula"), nxt(O("stove"))),
  scene=S(o("stove_1", 0.6, 0.2, graspable=False), o("spatula_1", 0.6, -0.02, size=(0.25, 0.06, 0.02)),
          o("spatula_2", 0.35, -0.35, size=(0.25, 0.06, 0.02))), out=["spatula_1"], note="spatula_1 sits beside the stove")
sec(H, "coordination", "retail-shelf")
I("put the soap on the shelf and the sponge in the bin", put(O("soap"), on(O("shelf"))), put(O("sponge"), in_(O("bin"))),
  scene=S(o("soap_1", 0.4, 0.2), o("sponge_1", 0.4, 0.0), o("shelf_1", 0.65, 0.25, size=(0.3, 0.2, 0.03), receptacle=True),
          o("bin_1", 0.65, -0.25, receptacle=True)),
  out=["soap_1", "shelf_1", "sponge_1", "bin_1"], note="two independent puts")
sec(H, "plural", "office")
I("put the pens in the cup", pick(O("pen", n="all")), place(HELD, in_(O("cup"))),
  scene=S(o("pen_1", 0.4, 0.2, size=(0.14, 0.01, 0.01)), o("pen_2", 0.4, 0.05, size=(0.14, 0.01, 0.01)),
          o("cup_1", 0.65, -0.2), o("cup_2", 0.65, 0.3)), out=[["pen_1", "pen_2"], "defer"],
  note="the pens are found; two cups: the destination is ambiguous")
sec(H, "region", "toddler-parent")
I("put the teddy on the left side of the table", put(O("teddy"), on(T("left"))))
