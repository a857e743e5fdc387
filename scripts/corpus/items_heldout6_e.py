"""heldout6, part E (author F9, ids 101-199 of each class): verbs, pronouns, cues, comparatives,
multi-word names, politeness, typos, unparsed words, corrections, and more crowd-3
descriptions. Conventions as in items_heldout6_d.py's docstring.
"""

from __future__ import annotations

from build import I, sec
from kit import *  # noqa: F401,F403

H = "heldout6"
CR = "crowd-3"
BP = "benchmark-paraphrase-5"
TC = "terse-command"
NN = "non-native-2"

# ============================================================================ verb
sec(H, "verb", BP, first=101)
I("hand over the sponge", pick(O("sponge")),
  scene=S(o("sponge_1", 0.5, 0.1, "green"), o("cup_1", 0.5, -0.2, "white")),
  out=["sponge_1"], note="ALOHA-style hand-over = pick")
I("stack the green block on the yellow block", put(O("block", c="green"), on(O("block", c="yellow"))),
  scene=S(o("block_1", 0.4, 0.2, "green"), o("block_2", 0.6, -0.1, "yellow"), o("block_3", 0.4, -0.25, "red")),
  out=["block_1", "block_2"], note="stack on = put on; equal 5 cm tops: full support")
I("lift the can and drop it into the bin", pick(O("can")), place(HELD, in_(O("bin"))),
  scene=S(o("can_1", 0.4, 0.2, "red"), o("bin_1", 0.65, -0.15, size=(0.25, 0.25, 0.2), receptacle=True)),
  out=["can_1", "bin_1"], note="RoboTurk-style lift + drop it into")

sec(H, "verb", TC, first=101)
I("fetch stapler", pick(O("stapler")),
  scene=S(o("stapler_1", 0.5, 0.1, "black", size=(0.15, 0.04, 0.05)), o("book_1", 0.5, -0.2, "blue")),
  out=["stapler_1"], note="free-text detector label; one stapler")

sec(H, "verb", NN, first=101)
I("Sir, kindly keep the pen on the book.", put(O("pen"), on(O("book"))),
  scene=S(o("pen_1", 0.4, 0.2, "blue", size=(0.14, 0.015, 0.015)), o("book_1", 0.6, -0.1, "red")),
  out=["pen_1", "book_1"], note="Indian English 'keep X on Y' = put; 'Sir, kindly' politeness")

# ============================================================================ verb-unsupported
sec(H, "verb-unsupported", BP, first=101)
I("press the red button", err=True, note="Meta-World style: pressing is unsupported, nothing else asked")
I("pick up the red block, place it in the drawer, then close the drawer",
  pick(O("block", c="red")), place(HELD, in_(O("drawer"))), top=("close the drawer",),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, -0.05, "blue"),
          o("drawer_1", 0.7, 0.0, receptacle=True)),
  out=["block_1", "drawer_1"], note="CALVIN chain: trailing unsupported step is a top-level span; the put does not depend on it")
I("push the slider to the left", err=True, note="CALVIN: sliding a slider is unsupported")

sec(H, "verb-unsupported", NN, first=101)
I("Window, please open.", err=True, note="verb-final; opening is unsupported")

# ============================================================================ pronoun
sec(H, "pronoun", CR, first=101)
I("pick up the yellow one and put it in the basket", pick(O("object", c="yellow")), place(HELD, in_(O("basket"))),
  scene=S(o("lemon_1", 0.35, 0.2, "yellow"), o("apple_1", 0.35, -0.05, "red"), o("basket_1", 0.7, 0.0, receptacle=True)),
  out=["lemon_1", "basket_1"], note="'the yellow one' without a noun: category object; one yellow object")

sec(H, "pronoun", BP, first=101)
I("grab the mug and set it down on the tray", pick(O("mug")), place(HELD, on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.2, "blue"), o("tray_1", 0.7, -0.1)),
  out=["mug_1", "tray_1"], note="'set it down on' = place held on")

sec(H, "pronoun", NN, first=101)
I("Banana take, then it plate on top put.", pick(O("banana")), place(HELD, on(O("plate"))),
  scene=S(o("banana_1", 0.35, 0.2, "yellow"), o("plate_1", 0.65, -0.1, "white")),
  out=["banana_1", "plate_1"], note="Japanese order with postposition 'on top' = on")

# ============================================================================ cue-scope
sec(H, "cue-scope", CR, first=101)
I("from my view, put the left cup on the right plate",
  put(O("cup"), on(O("plate")), af=("leftmost",), daf=("rightmost",), cue="user"),
  scene=S(o("cup_1", 0.35, 0.3, "white"), o("cup_2", 0.35, 0.1, "white"),
          o("plate_1", 0.65, 0.12, "white"), o("plate_2", 0.65, -0.15, "white"), user=True),
  out=["cup_2", "plate_1"], note="user across: user left = -y (cup_2), user right = +y (plate_1); cue covers both")
I("pick the leftmost bottle from your side and put it next to the rightmost bowl",
  pick(O("bottle"), af=("leftmost",), cue="robot"), place(HELD, nxt(O("bowl")), af=("rightmost",), cue="robot"),
  scene=S(o("bottle_1", 0.35, 0.25, "green"), o("bottle_2", 0.35, 0.05, "green"),
          o("bowl_1", 0.65, 0.15, "white"), o("bowl_2", 0.65, -0.15, "white")),
  out=["bottle_1", "bowl_2"], note="'from your side' = robot cue, on both primitives of the sentence")

sec(H, "cue-scope", NN, first=101)
I("In photo, left side mug take.", pick(O("mug"), af=("leftmost",), cue="camera"),
  scene=S(o("mug_1", 0.5, 0.2, "red"), o("mug_2", 0.5, -0.1, "red")),
  out=["mug_2"], note="'in photo' + side = camera cue; camera left = -y")

sec(H, "cue-scope", TC, first=101)
I("robot view. right block -> left box.", put(O("block"), in_(O("box")), af=("rightmost",), daf=("leftmost",), cue="robot"),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, -0.05, "red"),
          o("box_1", 0.7, 0.25, size=(0.15, 0.12, 0.1), receptacle=True), o("box_2", 0.7, -0.15, size=(0.15, 0.12, 0.1), receptacle=True)),
  out=["block_2", "box_1"], note="a leading cue keyword covers both; block 5 cm in a 12 cm box")

# ============================================================================ frame-conflict
sec(H, "frame-conflict", CR, first=101)
I("the cup on the left from my side, the robot's left", pick(O("cup"), af=("leftmost",), conflict=("user", "robot")),
  scene=S(o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, -0.1, "white"), user=True),
  out=["defer"], note="two viewers named for one side: conflict, clarify")

sec(H, "frame-conflict", NN, first=101)
I("From my side and from your side also, the left bowl take.", pick(O("bowl"), af=("leftmost",), conflict=("user", "robot")),
  scene=S(o("bowl_1", 0.5, 0.2, "white"), o("bowl_2", 0.5, -0.1, "white"), user=True),
  out=["defer"], note="both frames named in order user, robot")

# ============================================================================ comparative
sec(H, "comparative", CR, first=101)
I("the box that is larger than the cup", pick(O("box"), A("larger_than", O("cup"))),
  scene=S(o("box_1", 0.5, 0.25, "brown", size=(0.2, 0.15, 0.15)), o("box_2", 0.5, 0.0, "brown", size=(0.04, 0.04, 0.04)),
          o("cup_1", 0.5, -0.2, "white")),
  out=["box_1"], note="box_1 4500 cm3, cup 640 cm3, box_2 64 cm3")
I("bottle taller than the can", pick(O("bottle"), A("taller_than", O("can"))),
  scene=S(o("bottle_1", 0.5, 0.25, size=(0.07, 0.07, 0.22)), o("bottle_2", 0.5, 0.05, size=(0.07, 0.07, 0.08)),
          o("can_1", 0.5, -0.15)),
  out=["bottle_1"], note="22 cm vs 12 cm can vs 8 cm")
I("the bigger of the two jars", pick(O("jar"), af=("largest",)),
  scene=S(o("jar_1", 0.5, 0.2, size=(0.1, 0.1, 0.15)), o("jar_2", 0.5, -0.05, size=(0.06, 0.06, 0.08))),
  out=["jar_1"], note="README: the bigger of the two = largest")

sec(H, "comparative", NN, first=101)
I("The mug more small than the cup, please take.", pick(O("mug"), A("smaller_than", O("cup"))),
  scene=S(o("mug_1", 0.5, 0.25, size=(0.06, 0.06, 0.06)), o("mug_2", 0.5, 0.05, size=(0.11, 0.11, 0.12)),
          o("cup_1", 0.5, -0.15)),
  out=["mug_1"], note="Portuguese 'mais pequeno que' = smaller than")

# ============================================================================ multiword
sec(H, "multiword", CR, first=101)
I("the soda can next to the pepper shaker", pick(O("soda can"), nxt(O("pepper shaker"))),
  scene=S(o("pepper-shaker_1", 0.5, 0.0), o("soda-can_1", 0.5, 0.065), o("soda-can_2", 0.5, -0.35),
          o("salt-shaker_1", 0.5, 0.35)),
  out=["soda-can_1"], note="soda-can_1 2 cm from the shaker, soda-can_2 31 cm")
I("grab the tennis ball, not the golf ball", pick(O("tennis ball", ex=[O("golf ball")])),
  scene=S(o("tennis-ball_1", 0.5, 0.15, "yellow"), o("golf-ball_1", 0.5, -0.1, "white", size=(0.043, 0.043, 0.043))),
  out=["tennis-ball_1"], note="two kinds of ball, named in full")

sec(H, "multiword", BP, first=101)
I("put the toy car in the toy box", put(O("toy car"), in_(O("toy box"))),
  scene=S(o("toy-car_1", 0.35, 0.2, "red"), o("toy-box_1", 0.7, -0.1, size=(0.3, 0.25, 0.15), receptacle=True)),
  out=["toy-car_1", "toy-box_1"], note="toy car 5 cm wide fits the 25 cm toy box")
I("place the cream cheese box in the basket", put(O("cream cheese box"), in_(O("basket"))),
  scene=S(o("cream-cheese-box_1", 0.35, 0.2), o("basket_1", 0.7, -0.1, receptacle=True)),
  out=["cream-cheese-box_1", "basket_1"], note="multi-word name")

# ============================================================================ politeness
sec(H, "politeness", CR, first=101)
I("could you please get me the orange, thanks", pick(O("orange")),
  scene=S(o("orange_1", 0.5, 0.1, "orange"), o("lemon_1", 0.5, -0.15, "yellow")),
  out=["orange_1"], note="politeness consumed; one orange")

sec(H, "politeness", NN, first=101)
I("Excuse me, if possible, the scissors you can give me?", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.1, "red"), o("tape_1", 0.5, -0.15, size=(0.08, 0.08, 0.03))),
  out=["scissors_1"], note="question in topic-first order; scissors = one object")

# ============================================================================ typo
sec(H, "typo", CR, first=101)
I("the yelow cup", pick(O("cup", c="yellow")),
  scene=S(o("cup_1", 0.5, 0.2, "yellow"), o("cup_2", 0.5, -0.1, "blue")),
  out=["cup_1"], note="typo corrected")

sec(H, "typo", TC, first=101)
I("pik bannana", pick(O("banana")),
  scene=S(o("banana_1", 0.5, 0.1, "yellow"), o("apple_1", 0.5, -0.2, "red")),
  out=["banana_1"], note="two typos")
I("mugg -> tray", put(O("mug"), on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.2, "white"), o("tray_1", 0.7, -0.1)),
  out=["mug_1", "tray_1"], note="typo in the object")

sec(H, "typo", NN, first=101)
I("Put the spon inside of the bowl.", put(O("spoon"), in_(O("bowl"))),
  scene=S(o("spoon_1", 0.35, 0.2), o("bowl_1", 0.65, -0.1, "white", size=(0.16, 0.16, 0.07), receptacle=True)),
  out=["spoon_1", "bowl_1"], note="typo + 'inside of' (Portuguese 'dentro de') = in; 15 cm spoon, 3 cm wide")

# ============================================================================ unparsed
sec(H, "unparsed", CR, first=101)
I("the cup with the chipped rim", pick(O("cup"), un=["chipped rim"]),
  scene=S(o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, -0.1, "white")),
  out=["defer"], note="condition word on a part: reported")
I("the mug with its handle pointing toward the camera", pick(O("mug"), un=["handle pointing toward the camera"]),
  scene=S(o("mug_1", 0.5, 0.2, "blue"), o("mug_2", 0.5, -0.1, "blue")),
  out=["defer"], note="handle orientation: no slot")
I("the striped bowl on the right", pick(O("bowl"), af=("rightmost",), un=["striped"]),
  scene=S(o("bowl_1", 0.5, 0.2, "white"), o("bowl_2", 0.5, -0.1, "white")),
  out=["defer"], note="pattern word reported (README)")
I("the half-empty glass", pick(O("glass"), un=["half-empty"]),
  scene=S(o("glass_1", 0.5, 0.2), o("glass_2", 0.5, -0.1)),
  out=["defer"], note="fill level: no slot")

sec(H, "unparsed", BP, first=101)
I("put the dented can in the bin", put(O("can"), in_(O("bin")), un=["dented"]),
  scene=S(o("can_1", 0.35, 0.2, "red"), o("can_2", 0.35, -0.05, "red"), o("bin_1", 0.7, 0.0, size=(0.25, 0.25, 0.2), receptacle=True)),
  out=["defer"], note="condition word reported (README)")

sec(H, "unparsed", NN, first=101)
I("Take the cup having tea inside.", pick(O("cup"), un=["having tea inside"]),
  scene=S(o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, -0.1, "white")),
  out=["defer"], note="contents: no slot")

# ============================================================================ correction
sec(H, "correction", CR, first=101)
I("the red block, no wait, the green one", pick(O("block", c="green")),
  scene=S(o("block_1", 0.5, 0.2, "red"), o("block_2", 0.5, -0.1, "green")),
  out=["block_2"], note="later phrase replaces; 'one' = block")
I("put the cup on the plate, I mean the tray", put(O("cup"), on(O("tray"))),
  scene=S(o("cup_1", 0.35, 0.25, "white"), o("plate_1", 0.7, 0.25, "white"), o("tray_1", 0.7, -0.15)),
  out=["cup_1", "tray_1"], note="the destination is corrected")

sec(H, "correction", NN, first=101)
I("Left cup, sorry, right cup take.", pick(O("cup"), af=("rightmost",)),
  scene=S(o("cup_1", 0.5, 0.3, "white"), o("cup_2", 0.5, 0.1, "white"), cam=False),
  out=["cup_2"], note="robot frame only; the correction replaces the side")

sec(H, "correction", TC, first=101)
I("bowl. no. plate.", pick(O("plate")),
  scene=S(o("bowl_1", 0.5, 0.2, "white"), o("plate_1", 0.5, -0.1, "white")),
  out=["plate_1"], note="'no' between keywords marks a correction: the later word replaces")

# ============================================================================ more crowd-3
sec(H, "ordinal", CR, first=101)
I("of the four blue blocks, the one on the far right in the image",
  pick(O("block", c="blue"), af=("rightmost",), cue="camera"),
  scene=S(*row("block", 4, y0=0.3, dy=-0.15, colors=["blue"] * 4), o("block_5", 0.7, 0.45, "red")),
  out=["block_1"], note="camera right = +y: block_1; the red block farther right does not count")

sec(H, "relation", CR, first=101)
I("the white cup behind the black bowl", pick(O("cup", c="white"), behind(O("bowl", c="black"))),
  scene=S(o("bowl_1", 0.5, 0.0, "black"), o("cup_1", 0.7, 0.0, "white"), o("cup_2", 0.3, 0.0, "white")),
  out=["defer"], note="robot: behind = farther (cup_1); camera: behind = nearer the robot (cup_2); no cue")
I("the cup closest to the camera", pick(O("cup"), af=("frontmost",), cue="camera"),
  scene=S(o("cup_1", 0.3, 0.0, "white"), o("cup_2", 0.5, 0.1, "white"), o("cup_3", 0.7, -0.05, "white")),
  out=["cup_3"], note="closest to the camera = frontmost in the camera frame (large x)")

sec(H, "plain", CR, first=101)
I("the lone blue plate", pick(O("plate", c="blue")),
  scene=S(o("plate_1", 0.4, 0.25, "white"), o("plate_2", 0.4, 0.0, "blue"), o("plate_3", 0.4, -0.25, "white")),
  out=["plate_2"], note="'lone' describes the scene; one blue plate")
I("Green apple. There are 2 apples, the green", pick(O("apple", c="green")),
  scene=S(o("apple_1", 0.5, 0.15, "green"), o("apple_2", 0.5, -0.1, "red")),
  out=["apple_1"], note="clumsy crowd restatement; the count sentence describes the scene (docstring 2)")

sec(H, "attribute", CR, first=101)
I("the metal bowl, the shiny one", pick(O("bowl", m="metal"), un=["shiny"]),
  scene=S(o("bowl_1", 0.5, 0.15, material="metal"), o("bowl_2", 0.5, -0.1, material="ceramic")),
  out=["defer"], note="'shiny' has no attribute key: reported; the primitive clarifies")
I("red mug on the left of the two red mugs", pick(O("mug", c="red"), af=("leftmost",)),
  scene=S(o("mug_1", 0.5, 0.2, "red"), o("mug_2", 0.5, -0.05, "red"), o("mug_3", 0.5, -0.3, "white")),
  out=["defer"], note="no cue with a camera: robot and camera frames disagree")
