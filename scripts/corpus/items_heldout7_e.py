"""Heldout7 split, part E (author F11, ids 101-199 of each class): ``benchmark-paraphrase-6``,
task language in the style of manipulation benchmarks (LIBERO, CALVIN, RLBench, VIMA,
Language-Table, BEHAVIOR, RoboCasa) and human rewordings of it, written by hand (no task
string copied). Conventions: see ``items_heldout7_d.py``'s docstring.
"""

from build import I, sec
from kit import *

H = "heldout7"
TB = o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01)
B = "benchmark-paraphrase-6"

# ------------------------------------------------------------------ plain / multiword
sec(H, "plain", B, first=101)
I("set the black bowl down on top of the cookie box", put(O("bowl", "black"), on(O("cookie box"))),
  scene=S(o("bowl_1", 0.45, 0.2, "black"), o("bowl_2", 0.45, -0.2, "white"), o("cookie-box_1", 0.7, 0.0)),
  out=["bowl_1", "cookie-box_1"], note="two bowls, one black; 'on top of' = on")
I("lift the bowl onto the cabinet", put(O("bowl"), on(O("cabinet"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("plate_1", 0.4, -0.2), o("cabinet_1", 0.75, 0.0)), out=["bowl_1", "cabinet_1"],
  note="lift X onto Y = put on; one bowl, one cabinet")
I("toss the rubbish into the bin", put(O("rubbish"), in_(O("bin"))),
  scene=S(o("rubbish_1", 0.45, 0.15), o("tomato_1", 0.45, -0.15), o("bin_1", 0.7, -0.3, size=(0.25, 0.25, 0.3),
                                                                     receptacle=True)),
  out=["rubbish_1", "bin_1"], note="the detector's free-text name 'rubbish' as said; one bin")
I("get the cream cheese into the bowl", put(O("cream cheese"), in_(O("bowl"))),
  scene=S(o("cream-cheese_1", 0.4, 0.0), o("bowl_1", 0.7, 0.25, receptacle=True), o("bowl_2", 0.7, -0.25, receptacle=True)),
  out=["cream-cheese_1", "defer"],
  note="one cream cheese, so the pick executes; two identical bowls and nothing picks one: the place clarifies")
sec(H, "multiword", B, first=101)
I("rest the wine bottle on the wine rack", put(O("wine bottle"), on(O("wine rack"))),
  scene=S(o("wine-bottle_1", 0.4, 0.2), o("bottle_1", 0.4, -0.1), o("wine-rack_1", 0.75, 0.0, size=(0.3, 0.2, 0.12),
                                                                    receptacle=True)),
  out=["wine-bottle_1", "wine-rack_1"], note="'wine bottle' is not just any bottle; the plain bottle is a distractor")
I("put the cream cheese box on the cutting board", put(O("cream cheese box"), on(O("cutting board"))),
  scene=S(o("cream-cheese-box_1", 0.4, 0.2), o("butter_1", 0.4, -0.1),
          o("cutting-board_1", 0.7, 0.0, size=(0.3, 0.2, 0.02), receptacle=True)),
  out=["cream-cheese-box_1", "cutting-board_1"], note="both names stay whole")
I("lift the steak off the grill", pick(O("steak"), on(O("grill"))),
  scene=S(o("grill_1", 0.6, 0.2, size=(0.35, 0.25, 0.05), receptacle=True), o("steak_1", 0.6, 0.2, z=0.07,
                                                                            size=(0.12, 0.08, 0.03)),
          o("plate_1", 0.5, -0.25), o("steak_2", 0.5, -0.25, z=0.035, size=(0.12, 0.08, 0.03))), out=["steak_1"],
  note="'X off Y' with Y a support = on Y: steak_1 lies on the grill, steak_2 on the plate")
I("grab the mug off the dish rack and drop it in the sink",
  pick(O("mug"), on(O("dish rack"))), place(HELD, in_(O("sink"))),
  scene=S(o("dish-rack_1", 0.5, 0.3, size=(0.3, 0.2, 0.1), receptacle=True), o("mug_1", 0.5, 0.3, z=0.15),
          o("mug_2", 0.45, 0.0), o("sink_1", 0.7, -0.3, size=(0.4, 0.35, 0.15), receptacle=True)),
  out=["mug_1", "sink_1"], note="a rack is a support (off = on); mug_1 stands on the dish rack, mug_2 on the table")

# ------------------------------------------------------------------ pronoun / verb
sec(H, "pronoun", B, first=101)
I("pick the alphabet soup up and drop it into the basket",
  pick(O("alphabet soup")), place(HELD, in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2), o("tomato-sauce_1", 0.4, -0.1), o("basket_1", 0.7, 0.0, receptacle=True)),
  out=["alphabet-soup_1", "basket_1"], note="'it' = the held soup; 'drop it into' = place in")
I("lift the pepper shaker and set it down on the tray",
  pick(O("pepper shaker")), place(HELD, on(O("tray"))),
  scene=S(o("pepper-shaker_1", 0.4, 0.15), o("salt-shaker_1", 0.4, -0.15), o("tray_1", 0.7, 0.0)),
  out=["pepper-shaker_1", "tray_1"], note="the pepper shaker is not the salt shaker; 'set it down on' = place on")
I("slip the grasped block into the drawer", place(HELD, in_(O("drawer"))),
  scene=S(o("block_1", 0.4, 0.0, "red", z=0.3), o("block_2", 0.45, 0.25, "red"),
          o("drawer_1", 0.7, -0.2, receptacle=True), held="block_1"),
  out=["drawer_1"], note="'the grasped block' is the held object: only a place; one drawer")
sec(H, "verb", B, first=101)
I("grasp the salt shaker", pick(O("salt shaker")),
  scene=S(o("salt-shaker_1", 0.45, 0.15), o("pepper-shaker_1", 0.45, -0.15)), out=["salt-shaker_1"],
  note="grasp = pick; one salt shaker")
I("set the green block down beside the red block", put(O("block", "green"), nxt(O("block", "red"))),
  scene=S(o("block_1", 0.4, 0.25, "green"), o("block_2", 0.6, -0.2, "red"), o("block_3", 0.6, 0.05, "blue")),
  out=["block_1", "block_2"], note="beside = next to")
I("stack the red block up on top of the blue block", put(O("block", "red"), on(O("block", "blue"))),
  scene=S(o("block_1", 0.45, 0.2, "red"), o("block_2", 0.6, -0.15, "blue", receptacle=True),
          o("block_3", 0.45, -0.35, "green")), out=["block_1", "block_2"], note="stack X on Y = put on")
I("fetch the red cup for me", pick(O("cup", "red")),
  scene=S(o("cup_1", 0.5, 0.2, "red"), o("cup_2", 0.5, -0.2, "white")), out=["cup_1"],
  note="fetch = pick; 'for me' after a pick is handing over, consumed")

# ------------------------------------------------------------------ verb-unsupported
sec(H, "verb-unsupported", B, first=101)
I("pull open the cabinet's middle drawer, then drop the bowl inside", err=True,
  note="the put depends on the unsupported open: the whole instruction is an error")
I("switch the burner on and then set the frying pan on it", err=True,
  note="the pan goes on the burner only after turning it on: dependent, an error")
I("push the yellow block to the left edge of the board", err=True, note="push is unsupported")
I("rotate the blue block ninety degrees to the right", err=True, note="rotate is unsupported")
I("wipe the table with the sponge", err=True, note="wipe is unsupported")
I("set the moka pot onto the stove and then switch it on",
  put(O("moka pot"), on(O("stove"))), top=["switch it on"],
  scene=S(o("moka-pot_1", 0.4, 0.2), o("stove_1", 0.7, -0.1)), out=["moka-pot_1", "stove_1"],
  note="the put does not depend on the unsupported clause (reported top-level), so it executes")
I("drop the bowl in the drawer and shut it", put(O("bowl"), in_(O("drawer"))), top=["shut it"],
  scene=S(o("bowl_1", 0.4, 0.2), o("drawer_1", 0.7, -0.2, size=(0.3, 0.3, 0.1), receptacle=True)),
  out=["bowl_1", "drawer_1"], note="'shut it' comes after the put and is reported top-level; the put executes")

# ------------------------------------------------------------------ coordination / ellipsis / plural
sec(H, "coordination", B, first=101)
I("pack the sandwich and the red apple into the lunch box",
  put(O("sandwich"), in_(O("lunch box"))), put(O("apple", "red"), in_(O("lunch box"))),
  scene=S(o("sandwich_1", 0.4, 0.25, size=(0.12, 0.12, 0.04)), o("apple_1", 0.4, 0.0, "red"),
          o("apple_2", 0.4, -0.2, "green"), o("lunch-box_1", 0.7, -0.1, size=(0.25, 0.18, 0.08), receptacle=True)),
  out=["sandwich_1", "lunch-box_1", "apple_1", "lunch-box_1"],
  note="pack X into Y = put; a shared destination is repeated on each pair; apple_1 is the red apple")
I("both the ketchup and the alphabet soup go into the basket",
  put(O("ketchup"), in_(O("basket"))), put(O("alphabet soup"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.25), o("tomato-sauce_1", 0.4, 0.0), o("ketchup_1", 0.4, -0.25),
          o("basket_1", 0.7, 0.0, receptacle=True)),
  out=["ketchup_1", "basket_1", "alphabet-soup_1", "basket_1"],
  note="'both the X and the Y' is coordination (no count); 'X and Y go into Z' = put each; the tomato sauce stays")
sec(H, "ellipsis", B, first=101)
I("put the red mug on the left tray, and the white mug too",
  put(O("mug", "red"), on(O("tray")), daf=["leftmost"]), put(O("mug", "white"), on(DEST)),
  scene=S(o("tray_1", 0.75, 0.3), o("tray_2", 0.75, -0.3), o("mug_1", 0.4, 0.2, "red"), o("mug_2", 0.4, 0.0, "white"),
          o("mug_3", 0.4, -0.2, "blue"), cam=False),
  out=["mug_1", "tray_1", "mug_2", "tray_1"],
  note="'the left tray' (robot frame only) is tray_1; 'too' = on the same tray")
I("put the ketchup in the basket and the milk as well",
  put(O("ketchup"), in_(O("basket"))), put(O("milk"), in_(DEST)),
  scene=S(o("ketchup_1", 0.4, 0.2), o("milk_1", 0.4, -0.05), o("butter_1", 0.4, -0.3),
          o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["ketchup_1", "basket_1", "milk_1", "basket_1"], note="'as well' = in the same basket")
sec(H, "plural", B, first=101)
I("put all the cans in the basket", put(O("can", n="all"), in_(O("basket"))),
  scene=S(o("can_1", 0.4, 0.2), o("can_2", 0.4, -0.05), o("bottle_1", 0.4, -0.3), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=[["can_1", "can_2"], "basket_1", ["can_1", "can_2"], "basket_1"], note="a bare 'all the cans': both cans")
I("place the two lemons on the tray", put(O("lemon", n=2), on(O("tray"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lemon_2", 0.4, -0.05), o("lime_1", 0.4, -0.3), o("tray_1", 0.72, 0.0)),
  out=[["lemon_1", "lemon_2"], "tray_1", ["lemon_1", "lemon_2"], "tray_1"], note="exactly two lemons")
I("put the three blocks in the bowl", put(O("block", n=3), in_(O("bowl"))),
  scene=S(o("block_1", 0.4, 0.2), o("block_2", 0.4, -0.05), o("bowl_1", 0.72, 0.0, receptacle=True)),
  out=["defer"], note="three blocks asked for, two in the scene: the count does not hold, clarify")

# ------------------------------------------------------------------ positional
sec(H, "ordinal", B, first=101)
I("pick up the second block from the left and place it on the green plate",
  pick(O("block"), af=[("leftmost", 2)]), place(HELD, on(O("plate", "green"))),
  scene=S(*row("block", 3, x=0.4), o("plate_1", 0.75, 0.2, "green"), o("plate_2", 0.75, -0.2, "white"), cam=False),
  out=["block_2", "plate_1"], note="robot frame only: block_2; one green plate")
sec(H, "superlative", B, first=101)
I("put the largest bowl in the sink", put(O("bowl"), in_(O("sink")), af=["largest"]),
  scene=S(o("bowl_1", 0.4, 0.25), o("bowl_2", 0.4, 0.0, size=(0.2, 0.2, 0.08)), o("bowl_3", 0.4, -0.25, size=(0.1, 0.1, 0.05)),
          o("sink_1", 0.75, 0.0, size=(0.4, 0.35, 0.15), receptacle=True)),
  out=["bowl_2", "sink_1"], note="bowl_2 is the largest; it fits the sink")
sec(H, "relation", B, first=101)
I("pick the can that is left of the cracker box", pick(O("can"), left(O("cracker box"))),
  scene=S(o("cracker-box_1", 0.55, 0.0), o("can_1", 0.55, 0.2), o("can_2", 0.55, -0.2), cam=False), out=["can_1"],
  note="robot frame only: left = +y, can_1")
sec(H, "attribute", B, first=101)
I("the white mug goes in the microwave", put(O("mug", "white"), in_(O("microwave"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.4, -0.1, "black"), o("microwave_1", 0.75, 0.0, receptacle=True)),
  out=["mug_1", "microwave_1"], note="one white mug")
I("take the front black bowl and set it on the plate", put(O("bowl", "black"), on(O("plate")), af=["frontmost"]),
  scene=S(o("bowl_1", 0.35, 0.2, "black"), o("bowl_2", 0.65, 0.2, "black"), o("plate_1", 0.55, -0.25), cam=False),
  out=["bowl_1", "plate_1"], note="'the front X' = frontmost (like 'the left X'); robot frame only: bowl_1 is nearer the robot")

# ------------------------------------------------------------------ region / part
sec(H, "region", B, first=101)
I("place the orange juice on the right side of the table", put(O("orange juice"), on(T("right"))),
  scene=S(TB, o("orange-juice_1", 0.4, 0.2), o("milk_1", 0.4, 0.0), cam=False), out=["orange-juice_1", "table_1"],
  note="a region destination takes 'on'; robot frame only")
I("move the bowl to the center of the table", put(O("bowl"), on(T("center"))),
  scene=S(TB, o("bowl_1", 0.3, 0.35), o("plate_1", 0.3, -0.35)), out=["bowl_1", "table_1"],
  note="move X to Y = put; the centre region is frame-free")
sec(H, "part", B, first=101)
I("pick up the black marker and drop it in the caddy's back compartment",
  pick(O("marker", "black")), place(HELD, in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("marker_1", 0.4, 0.2, "black"), o("marker_2", 0.4, -0.2, "red"),
          o("caddy_1", 0.6, 0.0, z=0.05),
          o("compartment_back", 0.67, 0.0, cat="compartment", z=0.04, part_of="caddy_1", part="back compartment",
            receptacle=True),
          o("compartment_front", 0.53, 0.0, cat="compartment", z=0.04, part_of="caddy_1", part="front compartment",
            receptacle=True)),
  out=["marker_1", "compartment_back"], note="the caddy's back compartment (a declared part)")

# ------------------------------------------------------------------ other / correction / politeness / typo / unparsed / cue
sec(H, "other", B, first=101)
I("put one apple in the bowl and the other apple on the plate",
  put(O("apple"), in_(O("bowl"))), put(O("apple", other=True), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.15, "red"), o("apple_2", 0.4, -0.15, "red"), o("bowl_1", 0.72, 0.25, receptacle=True),
          o("plate_1", 0.72, -0.25)), out=["defer"],
  note="'one apple ... the other apple' with two identical apples defers (the lead's rule for 'one of the two X ... the other X')")
sec(H, "correction", B, first=101)
I("put the tomato sauce in the basket, no, the bbq sauce", put(O("bbq sauce"), in_(O("basket"))),
  scene=S(o("tomato-sauce_1", 0.4, 0.2), o("bbq-sauce_1", 0.4, -0.1), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["bbq-sauce_1", "basket_1"], note="the sauce named after 'no' replaces the tomato sauce")
sec(H, "politeness", B, first=101)
I("please put the butter on the plate, thank you", put(O("butter"), on(O("plate"))),
  scene=S(o("butter_1", 0.4, 0.1), o("cream-cheese_1", 0.4, -0.2), o("plate_1", 0.72, 0.0)), out=["butter_1", "plate_1"],
  note="politeness consumed")
sec(H, "typo", B, first=101)
I("put the choclate pudding in the basket", put(O("chocolate pudding"), in_(O("basket"))),
  scene=S(o("chocolate-pudding_1", 0.4, 0.1), o("milk_1", 0.4, -0.2), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["chocolate-pudding_1", "basket_1"], note="chocolate corrected")
sec(H, "unparsed", B, first=101)
I("place the polka dot bowl into the green pan",
  pick(O("bowl"), un=["polka dot"]), place(HELD, in_(O("pan", "green"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("bowl_2", 0.4, -0.2), o("pan_1", 0.72, 0.0, "green", size=(0.25, 0.25, 0.05),
                                                             receptacle=True)),
  out=["defer"], note="a pattern word has no attribute key: reported on the pick, so it defers")
sec(H, "cue-scope", B, first=101)
I("from the camera's view, put the leftmost cup on the plate",
  put(O("cup"), on(O("plate")), af=["leftmost"], cue="camera"),
  scene=S(o("cup_1", 0.4, 0.2), o("cup_2", 0.4, -0.2), o("plate_1", 0.72, 0.0)), out=["cup_2", "plate_1"],
  note="cue camera on both primitives; the camera's left is -y: cup_2")
sec(H, "plain", B, first=101)
I("Task: place the salad_dressing into the basket", put(O("salad dressing"), in_(O("basket"))),
  scene=S(o("salad-dressing_1", 0.4, 0.15), o("bbq-sauce_1", 0.4, -0.15), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["salad-dressing_1", "basket_1"],
  note="a benchmark's 'Task:' label is formatting; an underscore name is read as its words")
I("KITCHEN_SCENE4: put the frying pan on the stove", put(O("frying pan"), on(O("stove"))),
  scene=S(o("frying-pan_1", 0.4, 0.2), o("pot_1", 0.4, -0.2), o("stove_1", 0.75, 0.0)),
  out=["frying-pan_1", "stove_1"], note="the scene label is formatting; one pan, one stove")
I("pick up the orange and place it in the basket", pick(O("orange")), place(HELD, in_(O("basket"))),
  scene=S(o("orange_1", 0.4, 0.2, "orange"), o("lemon_1", 0.4, -0.1), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["orange_1", "basket_1"], note="the fruit named orange (category), one of it")
