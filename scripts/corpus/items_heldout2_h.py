"""Heldout2 split (session 4, untouched), part H: the thinner classes (frame conflicts, typos,
self-corrections, cue scope) in the new voices. Written from the schema and the README
conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

sec(H, "frame-conflict", "elderly")
I("The jug on my right, that is, on your right, dear", pick(O("jug"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(o("jug_1", 0.45, 0.15), o("jug_2", 0.45, -0.15)), out=["defer"],
  note="'that is' restates the side in the other viewer's frame: two cues for one phrase, clarify")
sec(H, "frame-conflict", "second-language")
I("Take left bottle, left for me.", pick(O("bottle"), af=["leftmost"], cue="user"),
  scene=S(o("bottle_1", 0.45, 0.15), o("bottle_2", 0.45, -0.15)), out=["bottle_2"],
  note="one cue restated ('left for me' = from my view): user left = -y; no conflict", cls="cue-scope")

sec(H, "typo", "asr")
I("pick up the read cup and put it on the plait", put(O("cup", "red"), on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.15, "red"), o("cup_2", 0.4, -0.05, "green"), o("plate_1", 0.68, -0.15)),
  out=["cup_1", "plate_1"], note="homophones corrected: read = red, plait = plate")
sec(H, "typo", "lab-tech")
I("grab the beeker next to the flsk", pick(O("beaker"), nxt(O("flask"))),
  scene=S(o("flask_1", 0.5, 0.2), o("beaker_1", 0.5, 0.08), o("beaker_2", 0.45, -0.25)), out=["beaker_1"],
  note="typos corrected; beaker_1 stands beside the flask")
sec(H, "typo", "kitchen")
I("put the spatual in the drawr", put(O("spatula"), in_(O("drawer"))),
  scene=S(o("spatula_1", 0.4, 0.15), o("drawer_1", 0.68, -0.2, receptacle=True, graspable=False)),
  out=["spatula_1", "drawer_1"], note="typos corrected")

sec(H, "correction", "teen-chat")
I("grab the blue mug wait no the black 1", pick(O("mug", "black")),
  scene=S(o("mug_1", 0.45, 0.15, "blue"), o("mug_2", 0.45, -0.15, "black")), out=["mug_2"],
  note="'wait no' retracts the blue mug; 'the black 1' = the black mug")
sec(H, "correction", "warehouse")
I("put the tote on the cart, sorry, on the pallet", put(O("tote"), on(O("pallet"))),
  scene=S(o("tote_1", 0.4, 0.15), o("cart_1", 0.7, 0.2, size=(0.3, 0.2, 0.05), receptacle=True),
          o("pallet_1", 0.7, -0.2, size=(0.3, 0.3, 0.03), receptacle=True)), out=["tote_1", "pallet_1"],
  note="the destination is corrected: the cart is retracted")
sec(H, "correction", "kitchen")
I("hand me the whisk, I mean the ladle", pick(O("ladle")),
  scene=S(o("whisk_1", 0.45, 0.15), o("ladle_1", 0.45, -0.15)), out=["ladle_1"], note="'I mean' corrects")

sec(H, "cue-scope", "lab-tech")
I("from the camera's point of view, grab the rightmost beaker and set it behind the flask",
  pick(O("beaker"), af=["rightmost"], cue="camera"), place(HELD, behind(O("flask")), cue="camera"),
  scene=S(o("beaker_1", 0.45, 0.2), o("beaker_2", 0.45, -0.2), o("flask_1", 0.55, 0.0)), out=["beaker_1", "flask_1"],
  note="camera across: its right = +y; the cue covers both primitives")
sec(H, "cue-scope", "elderly")
I("Looking from where I am, take the mug on the right and put it on the tray, please",
  pick(O("mug"), af=["rightmost"], cue="user"), place(HELD, on(O("tray")), cue="user"),
  scene=S(o("mug_1", 0.4, 0.2), o("mug_2", 0.4, -0.2), o("tray_1", 0.68, 0.0)), out=["mug_1", "tray_1"],
  note="the user across the table: their right = +y")
