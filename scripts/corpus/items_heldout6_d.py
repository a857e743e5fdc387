"""heldout6, part D (author F9, ids 101-199 of each class): the untouched third fresh split of
session 5.

Written by hand from the program schema (refguard/language/query.py, interfaces.md), the
conventions of src/refguard/data/corpus/README.md and the call format of kit.py / build.py only:
no parser, grounder or bench was run on these items, and no other items file's sentences, no
corpus jsonl, no parser source or parser test was read. Scene labels follow docs/grounding.md
(frames, receptacle fit) and were cross-checked with check_labels.py's label_problems only.

Frames in the scenes: the robot's left is +y, its front is small x; the standard external
camera (and the user, when posed) stands across the table, so its left is -y and its front is
large x. With no cue and a directional word, the robot frame and the camera (and user) frame
both count, and a disagreement defers; ``S(..., cam=False)`` scenes offer the robot frame only.

Voices (new to the corpus): ``crowd-3`` (crowd-worker referring descriptions of one of several
duplicates on a table photo: colour, position, neighbours, counts; clumsy, over- or
under-specified; a command or a bare phrase), ``benchmark-paraphrase-5`` (task language in the
style of RT-2 / ALOHA / RoboTurk / CALVIN chains / Meta-World, reworded by hand),
``terse-command`` (keyword commands), ``non-native-2`` (L1 transfer from Japanese, Hindi and
Portuguese: topic-first and verb-final order, dropped or extra articles, "of colour X").

Conventions beyond the README (a co-author could label these differently):

1. "in the photo / in the picture / in the image" with a side or a rank = the camera cue (the
   photo is the external camera's view); without a side it is consumed.
2. A crowd worker's count ("there are three cups, take the ...", "one of the 3 mugs", "of the
   four") adds no ``count``: it describes the scene, not the referent.
3. A terse command is read left to right: a noun (with its modifiers, "left one" = the
   leftmost of that noun) is the object to pick, "-> Y" / "into Y" / "onto Y" / "to Y" the
   destination (by the landmark's kind, README); the full stops between keywords are
   formatting. A terse "X. Y." with no preposition is not read as a destination (never used).
4. Verb-final order ("the red cup, please take", "apple bowl inside put") is the command it
   names; a Japanese-style postposition ("bowl inside", "plate on top") is the preposition.
   "of colour X" / "of X colour" = colour X; "more big" / "most big" = larger / largest
   (README); "the cup of the left" = the leftmost cup; Indian-English "kindly", "do the
   needful", a trailing emphatic "only" are politeness / emphasis, consumed; "wala" after an
   adjective ("the blue wala") = "one".
5. Benchmark verbs: "move X near / next to / to the left of Y" = put X with that relation
   (placeable); "stack X on Y" = put on; "lift X and drop it in Y" = put in; "hand over X" =
   pick X; a CALVIN-style chain's trailing unsupported step ("then close the drawer", "then
   push the slider") is a top-level span and the supported steps before it still execute
   when they do not depend on it; an unsupported step alone (Meta-World "press the button",
   "open the window") is an error.
6. "the one beside / touching Y" = next_to Y; "the one by Y" = near Y (README); "between Y and
   Z" = between.
7. "closest to the camera" = ``frontmost`` with the camera cue (like "closest to me" = the
   user cue); "keep X on / in Y" (Indian English) = put; "set it down on Y" = place it on Y.
8. A leading or trailing scene remark of a crowd worker ("there are 2 apples", "the lone",
   "the only ... on the table") adds nothing; "lone" / "only" are consumed. A description word
   with no attribute key ("shiny", "striped", "half-empty", "chipped") is reported.
9. A terse "no." between keywords ("bowl. no. plate.") marks a self-correction: the later
   keyword replaces the earlier one.
"""

from __future__ import annotations

from build import I, sec
from kit import *  # noqa: F401,F403

H = "heldout6"
CR = "crowd-3"
BP = "benchmark-paraphrase-5"
TC = "terse-command"
NN = "non-native-2"


# ============================================================================ plain
sec(H, "plain", CR, first=101)
I("the green bottle", pick(O("bottle", c="green")),
  scene=S(o("bottle_1", 0.5, 0.2, "green"), o("bottle_2", 0.5, -0.1, "brown"), o("bottle_3", 0.6, 0.05, "brown")),
  out=["bottle_1"], note="one green bottle among three")
I("Pick up the only banana.", pick(O("banana")),
  scene=S(o("banana_1", 0.5, 0.1, "yellow"), o("apple_1", 0.45, -0.2, "red"), o("apple_2", 0.6, -0.05, "red")),
  out=["banana_1"], note="'only' describes the scene; one banana")
I("grab the tomato", pick(O("tomato")),
  scene=S(o("tomato_1", 0.45, 0.0, "red"), o("tomato_2", 0.6, 0.2, "red")),
  out=["defer"], note="under-specified: two identical tomatoes")
I("mug on the table, that one", pick(O("mug"), on(O("table"))),
  scene=S(o("table_1", 0.5, 0.0, z=-0.01), o("mug_1", 0.5, 0.1, "blue"), o("mug_2", 0.5, -0.15, "white")),
  out=["defer"], note="under-specified: both mugs stand on the table")
I("Please the spoon.", pick(O("spoon")),
  scene=S(o("spoon_1", 0.45, 0.1), o("fork_1", 0.45, -0.1), o("knife_1", 0.6, 0.0)),
  out=["spoon_1"], note="clumsy crowd phrase, bare phrase = pick; one spoon")

sec(H, "plain", BP, first=101)
I("pick up the coke can", pick(O("coke can")),
  scene=S(o("coke-can_1", 0.5, 0.1, "red", size=(0.066, 0.066, 0.12)), o("sponge_1", 0.5, -0.15, "yellow")),
  out=["coke-can_1"], note="RT-2 style noun as a multi-word name; one coke can")
I("lift the sponge off the table", pick(O("sponge"), on(O("table"))),
  scene=S(o("table_1", 0.5, 0.0, z=-0.01), o("sponge_1", 0.5, 0.1, "yellow"), o("bowl_1", 0.5, -0.2, "white")),
  out=["sponge_1"], note="'off the table' = on the table (a support); one sponge")
I("put the carrot inside the cooking pot", put(O("carrot"), in_(O("cooking pot"))),
  scene=S(o("carrot_1", 0.4, 0.2, "orange"), o("cooking-pot_1", 0.6, -0.1, "silver", size=(0.2, 0.2, 0.12), receptacle=True)),
  out=["carrot_1", "cooking-pot_1"], note="carrot 3 cm wide fits the 20 cm pot")
I("set the red apple down onto the plate", put(O("apple", c="red"), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.2, "red"), o("plate_1", 0.6, -0.1, "white")),
  out=["apple_1", "plate_1"], note="one apple, one plate")

sec(H, "plain", TC, first=101)
I("banana.", pick(O("banana")),
  scene=S(o("banana_1", 0.5, 0.0, "yellow"), o("lemon_1", 0.5, 0.25, "yellow")),
  out=["banana_1"], note="one-word terse command = pick; one banana")
I("lemon -> bowl", put(O("lemon"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.2, "yellow"), o("bowl_1", 0.6, -0.1, "white", receptacle=True)),
  out=["lemon_1", "bowl_1"], note="'->' = into a container; lemon 6-7 cm fits the 13 cm bowl")
I("block onto tray", put(O("block"), on(O("tray"))),
  scene=S(o("block_1", 0.4, 0.25, "blue"), o("tray_1", 0.6, -0.1)),
  out=["block_1", "tray_1"], note="terse put on a support")

sec(H, "plain", NN, first=101)
I("Please take the apple.", pick(O("apple")),
  scene=S(o("apple_1", 0.5, 0.0, "green"), o("orange_1", 0.5, 0.25, "orange")),
  out=["apple_1"], note="plain, one apple")
I("Apple, bowl inside please put.", put(O("apple"), in_(O("bowl"))),
  scene=S(o("apple_1", 0.4, 0.25, "red"), o("bowl_1", 0.6, -0.1, "blue", receptacle=True)),
  out=["apple_1", "bowl_1"], note="Japanese order: object, destination + postposition, verb last")
I("Kindly give me the marker only.", pick(O("marker")),
  scene=S(o("marker_1", 0.5, 0.1, "black"), o("book_1", 0.5, -0.2, "red")),
  out=["marker_1"], note="Indian English politeness + emphatic 'only' consumed; one marker")
I("Take the cup of colour blue.", pick(O("cup", c="blue")),
  scene=S(o("cup_1", 0.5, 0.2, "blue"), o("cup_2", 0.5, -0.05, "yellow")),
  out=["cup_1"], note="'of colour blue' = blue (Portuguese/Hindi transfer)")
I("Put banana on plate, please.", put(O("banana"), on(O("plate"))),
  scene=S(o("banana_1", 0.35, 0.2, "yellow"), o("plate_1", 0.6, -0.1, "white")),
  out=["banana_1", "plate_1"], note="article drop; banana 18x5 cm on a 20 cm plate: support ok")

# ============================================================================ ordinal
sec(H, "ordinal", CR, first=101)
I("second cup from the left in the photo", pick(O("cup"), af=(("leftmost", 2),), cue="camera"),
  scene=S(*row("cup", 4, y0=0.3, dy=-0.2, colors=["white"] * 4)),
  out=["cup_3"], note="camera left = robot right: camera order cup_4, cup_3, ... -> cup_3")
I("the 2nd white cup counting from the right", pick(O("cup", c="white"), af=(("rightmost", 2),)),
  scene=S(*row("cup", 3, colors=["white", "white", "white"])),
  out=["cup_2"], note="second of three = the middle one in both frames")
I("third mug from the left, there are four mugs", pick(O("mug"), af=(("leftmost", 3),)),
  scene=S(*row("mug", 4, colors=["blue"] * 4)),
  out=["defer"], note="robot frame mug_3, camera frame mug_2: no cue, frames disagree")
I("the 3rd block from the right side from the robot's point of view",
  pick(O("block"), af=(("rightmost", 3),), cue="robot"),
  scene=S(*row("block", 5, y0=0.3, dy=-0.15, colors=["red"] * 5)),
  out=["block_3"], note="robot right = -y: order block_5, block_4, block_3")

sec(H, "ordinal", TC, first=101)
I("cup. second from left. your left.", pick(O("cup"), af=(("leftmost", 2),), cue="robot"),
  scene=S(*row("cup", 4, colors=["red"] * 4)),
  out=["cup_2"], note="robot frame: cup_1 leftmost, cup_2 second")
I("last bottle on right -> basket", put(O("bottle"), in_(O("basket")), af=("rightmost",)),
  scene=S(*row("bottle", 3, x=0.4, colors=["green"] * 3), o("basket_1", 0.75, 0.0, receptacle=True), cam=False),
  out=["bottle_3", "basket_1"], note="README: last X on the right = rightmost; robot frame only (no camera)")

sec(H, "ordinal", NN, first=101)
I("From left side, second one bowl please take.", pick(O("bowl"), af=(("leftmost", 2),)),
  scene=S(*row("bowl", 3, colors=["white"] * 3)),
  out=["bowl_2"], note="Japanese order; 'one' after the ordinal; second of three is the middle in both frames")
I("Take the first glass of the left.", pick(O("glass"), af=("leftmost",)),
  scene=S(*row("glass", 3), cam=False),
  out=["glass_1"], note="'of the left' (Portuguese 'da esquerda') = from the left; robot frame only")

sec(H, "ordinal", BP, first=101)
I("pick up the fourth block from the left and place it in the bin",
  pick(O("block"), af=(("leftmost", 4),)), place(HELD, in_(O("bin"))),
  scene=S(*row("block", 5, x=0.4, y0=0.3, dy=-0.15, colors=["yellow"] * 5), o("bin_1", 0.75, 0.0, size=(0.25, 0.25, 0.15), receptacle=True), cam=False),
  out=["block_4", "bin_1"], note="robot frame only: 4th from +y = block_4")

# ============================================================================ superlative
sec(H, "superlative", CR, first=101)
I("biggest one of the 3 bowls", pick(O("bowl"), af=("largest",)),
  scene=S(o("bowl_1", 0.5, 0.3, "white", size=(0.1, 0.1, 0.05)), o("bowl_2", 0.5, 0.05, "white", size=(0.18, 0.18, 0.08)),
          o("bowl_3", 0.5, -0.2, "white", size=(0.12, 0.12, 0.06))),
  out=["bowl_2"], note="clearly largest bowl_2; 'of the three' no count")
I("smallest red ball", pick(O("ball", c="red"), af=("smallest",)),
  scene=S(o("ball_1", 0.5, 0.2, "red", size=(0.09, 0.09, 0.09)), o("ball_2", 0.5, 0.0, "red", size=(0.05, 0.05, 0.05)),
          o("ball_3", 0.5, -0.2, "blue", size=(0.03, 0.03, 0.03))),
  out=["ball_2"], note="the blue ball is smaller but not red")
I("the tallest bottle, the one at the back", pick(O("bottle"), af=("tallest", "backmost")),
  scene=S(o("bottle_1", 0.4, 0.1, "clear", size=(0.07, 0.07, 0.2)), o("bottle_2", 0.7, -0.1, "clear", size=(0.07, 0.07, 0.3))),
  out=["bottle_2"], note="over-specified: the tallest bottle (10 cm taller) is also the back one in the robot frame; in the camera frame 'back' fits the short one but 'tallest' then fails, so only bottle_2 fits both words in some frame")

sec(H, "superlative", NN, first=101)
I("Give the most big box.", pick(O("box"), af=("largest",)),
  scene=S(o("box_1", 0.5, 0.2, "brown", size=(0.2, 0.15, 0.15)), o("box_2", 0.5, -0.1, "brown", size=(0.1, 0.08, 0.08))),
  out=["box_1"], note="'most big' = largest (README)")
I("Smallest wala cup, please pick.", pick(O("cup"), af=("smallest",)),
  scene=S(o("cup_1", 0.5, 0.2, "white", size=(0.05, 0.05, 0.06)), o("cup_2", 0.5, -0.05, "white", size=(0.09, 0.09, 0.12))),
  out=["cup_1"], note="Hindi 'wala' = one, verb last")

sec(H, "superlative", BP, first=101)
I("move the largest can next to the plate", put(O("can"), nxt(O("plate")), af=("largest",)),
  scene=S(o("can_1", 0.4, 0.25, "red", size=(0.08, 0.08, 0.15)), o("can_2", 0.4, 0.0, "red", size=(0.05, 0.05, 0.08)),
          o("plate_1", 0.65, -0.2, "white")),
  out=["can_1", "plate_1"], note="move X next to Y = put next_to (placeable)")

# ============================================================================ middle
sec(H, "middle", CR, first=101)
I("the middle one of the three yellow cups", pick(O("cup", c="yellow"), af=("middle",)),
  scene=S(*row("cup", 3, colors=["yellow"] * 3), o("cup_4", 0.75, 0.0, "red")),
  out=["cup_2"], note="middle of the three yellow cups; same in both frames")
I("grab the cup thats in the middle", pick(O("cup"), af=("middle",)),
  scene=S(*row("cup", 4, colors=["white"] * 4)),
  out=["defer"], note="four in a row: no single middle cup")

sec(H, "middle", TC, first=101)
I("middle jar -> tray", put(O("jar"), on(O("tray")), af=("middle",)),
  scene=S(*row("jar", 3, x=0.4), o("tray_1", 0.7, 0.0)),
  out=["jar_2", "tray_1"], note="middle of three jars (both frames); '->' a support = on")

sec(H, "middle", NN, first=101)
I("The plate of the middle, put the pear on it.", put(O("pear"), on(O("plate")), daf=("middle",)),
  scene=S(*row("plate", 3, x=0.6, y0=0.3, dy=-0.25), o("pear_1", 0.3, 0.0, "green")),
  out=["pear_1", "plate_2"], note="topic first ('o prato do meio'); middle of three plates")

# ============================================================================ negation
sec(H, "negation", CR, first=101)
I("the mug that is not white", pick(O("mug", ex=[X(c="white")])),
  scene=S(o("mug_1", 0.5, 0.2, "white"), o("mug_2", 0.5, 0.0, "white"), o("mug_3", 0.5, -0.2, "black")),
  out=["mug_3"], note="two white, one black")
I("Not the blue block, the other block", pick(O("block", ex=[O("block", c="blue")])),
  scene=S(o("block_1", 0.5, 0.15, "blue"), o("block_2", 0.5, -0.1, "green")),
  out=["block_2"], note="README: contrast 'other' with a negation adds no other flag; the exclude entry keeps its noun")
I("the apple not in the bowl", pick(O("apple"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2, "white", receptacle=True), o("apple_1", 0.5, 0.2, "red", z=0.05), o("apple_2", 0.5, -0.15, "red")),
  out=["apple_2"], note="apple_1 sits in the bowl (bottom 1 cm)")

sec(H, "negation", NN, first=101)
I("Red one is not, green bottle take.", pick(O("bottle", c="green", ex=[X(c="red")])),
  scene=S(o("bottle_1", 0.5, 0.15, "red"), o("bottle_2", 0.5, -0.1, "green")),
  out=["bottle_2"], note="Japanese-like order: 'not the red one, take the green bottle'")

sec(H, "negation", TC, first=101)
I("spoon, not metal", pick(O("spoon", ex=[X(m="metal")])),
  scene=S(o("spoon_1", 0.5, 0.2, material="metal"), o("spoon_2", 0.5, -0.1, material="wood")),
  out=["spoon_2"], note="terse exclusion of the material")

# ============================================================================ exclusion
sec(H, "exclusion", CR, first=101)
I("any of the cups except the red one", pick(O("cup", ex=[X(c="red")])),
  scene=S(o("cup_1", 0.5, 0.2, "red"), o("cup_2", 0.5, -0.1, "blue")),
  out=["cup_2"], note="'any of the Xs' is one X (README); one non-red cup")
I("grab a fruit but not the lemon", pick(O("fruit", ex=[O("lemon")])),
  scene=S(o("lemon_1", 0.5, 0.2, "yellow"), o("apple_1", 0.5, -0.1, "red")),
  out=["apple_1"], note="general head 'fruit'; lemon excluded; apple the only other fruit")

sec(H, "exclusion", BP, first=101)
I("put every block except the green one in the box", put(O("block", n="all", ex=[X(c="green")]), in_(O("box"))),
  scene=S(o("block_1", 0.35, 0.25, "red"), o("block_2", 0.35, 0.05, "blue"), o("block_3", 0.35, -0.15, "green"),
          o("box_1", 0.7, 0.0, "brown", size=(0.25, 0.2, 0.12), receptacle=True)),
  out=[["block_1", "block_2"], "box_1", ["block_1", "block_2"], "box_1"],
  note="every = all; two non-green blocks, each 5 cm into a 20 cm box")

sec(H, "exclusion", NN, first=101)
I("All the fruits you take, only banana leave.", pick(O("fruit", n="all", ex=[O("banana")])),
  scene=S(o("apple_1", 0.5, 0.2, "red"), o("banana_1", 0.5, -0.15, "yellow"), o("pear_1", 0.65, 0.05, "green")),
  out=[["apple_1", "pear_1"], "defer"],
  note="'all except the banana'; one gripper: second pick with nothing placed defers")

# ============================================================================ other
sec(H, "other", CR, first=101)
I("put the red cup on the white plate and then the other cup in the bowl",
  put(O("cup", c="red"), on(O("plate", c="white"))), put(O("cup", other=True), in_(O("bowl"))),
  scene=S(o("cup_1", 0.35, 0.25, "red"), o("cup_2", 0.35, 0.0, "white"), o("plate_1", 0.65, 0.2, "white"),
          o("bowl_1", 0.65, -0.15, "blue", size=(0.15, 0.15, 0.07), receptacle=True)),
  out=["cup_1", "plate_1", "cup_2", "bowl_1"], note="other = not the first primitive's cup; cup 8 cm fits 15 cm bowl")

sec(H, "other", BP, first=101)
I("pick up the yellow sponge and put it in the sink, then the other sponge on the rack",
  pick(O("sponge", c="yellow")), place(HELD, in_(O("sink"))), put(O("sponge", other=True), on(O("rack"))),
  scene=S(o("sponge_1", 0.35, 0.25, "yellow"), o("sponge_2", 0.35, 0.05, "green"),
          o("sink_1", 0.7, 0.25, size=(0.35, 0.3, 0.15), receptacle=True), o("rack_1", 0.7, -0.2)),
  out=["sponge_1", "sink_1", "sponge_2", "rack_1"], note="other = not the sponge picked first; 10x6 cm sponge on a 25x15 cm rack")

sec(H, "other", NN, first=101)
I("This bowl no, other bowl give me.", pick(O("bowl", other=True)),
  scene=S(o("bowl_1", 0.5, 0.15, "white"), o("bowl_2", 0.5, -0.1, "white")),
  out=["defer"], note="'this' has no referent in the program: other with nothing earlier defers (README)")

# ============================================================================ coordination
sec(H, "coordination", BP, first=101)
I("put the apple and the orange in the basket",
  put(O("apple"), in_(O("basket"))), put(O("orange"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("orange_1", 0.35, -0.05, "orange"), o("basket_1", 0.7, 0.0, receptacle=True)),
  out=["apple_1", "basket_1", "orange_1", "basket_1"], note="shared destination repeated on each place (README)")
I("pick the blue block and the red block", pick(O("block", c="blue")), pick(O("block", c="red")),
  scene=S(o("block_1", 0.5, 0.2, "blue"), o("block_2", 0.5, -0.1, "red")),
  out=["block_1", "defer"], note="one gripper: the second pick defers")

sec(H, "coordination", TC, first=101)
I("fork, knife -> tray", put(O("fork"), on(O("tray"))), put(O("knife"), on(O("tray"))),
  scene=S(o("fork_1", 0.35, 0.2), o("knife_1", 0.35, -0.05), o("tray_1", 0.7, 0.0, size=(0.35, 0.25, 0.03))),
  out=["fork_1", "tray_1", "knife_1", "tray_1"], note="terse list with one destination")

sec(H, "coordination", NN, first=101)
I("Lemon and lime, both in bowl put.", put(O("lemon"), in_(O("bowl"))), put(O("lime"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.35, 0.2, "yellow"), o("lime_1", 0.35, -0.05, "green"),
          o("bowl_1", 0.65, 0.0, "white", size=(0.16, 0.16, 0.07), receptacle=True)),
  out=["lemon_1", "bowl_1", "lime_1", "bowl_1"], note="verb last; 'both' sums the coordination (no count)")

sec(H, "coordination", CR, first=101)
I("move the cup to the plate and the mug to the tray", put(O("cup"), on(O("plate"))), put(O("mug"), on(O("tray"))),
  scene=S(o("cup_1", 0.35, 0.25, "white"), o("mug_1", 0.35, -0.05, "black"), o("plate_1", 0.7, 0.25, "white"),
          o("tray_1", 0.7, -0.15)),
  out=["cup_1", "plate_1", "mug_1", "tray_1"], note="'to' a support = on")

# ============================================================================ plural
sec(H, "plural", CR, first=101)
I("both of the green cans", pick(O("can", c="green", n=2)),
  scene=S(o("can_1", 0.5, 0.25, "green"), o("can_2", 0.5, 0.05, "green"), o("can_3", 0.5, -0.15, "red")),
  out=[["can_1", "can_2"], "defer"], note="plural pick without a place: first member, second defers")

sec(H, "plural", BP, first=101)
I("put all the blocks in the box", put(O("block", n="all"), in_(O("box"))),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, -0.05, "blue"),
          o("box_1", 0.7, 0.0, size=(0.2, 0.2, 0.12), receptacle=True)),
  out=[["block_1", "block_2"], "box_1", ["block_1", "block_2"], "box_1"], note="two blocks into a 20 cm box")
I("place the two bananas on the plate", put(O("banana", n=2), on(O("plate"))),
  scene=S(o("banana_1", 0.35, 0.25, "yellow"), o("banana_2", 0.35, 0.0, "yellow"), o("banana_3", 0.35, -0.25, "yellow"),
          o("plate_1", 0.7, 0.0, "white")),
  out=["defer"], note="count 2 but three bananas in the scene")

sec(H, "plural", TC, first=101)
I("3 cups -> tray", put(O("cup", n=3), on(O("tray"))),
  scene=S(*row("cup", 3, x=0.35, colors=["white"] * 3), o("tray_1", 0.7, 0.0, size=(0.35, 0.25, 0.03))),
  out=[["cup_1", "cup_2", "cup_3"], "tray_1"] * 3, note="digit count 3, three cups")

sec(H, "plural", NN, first=101)
I("The apples, all, inside the basket put.", put(O("apple", n="all"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("apple_2", 0.35, -0.05, "green"), o("basket_1", 0.7, 0.0, receptacle=True)),
  out=[["apple_1", "apple_2"], "basket_1", ["apple_1", "apple_2"], "basket_1"], note="verb-final plural put")

# ============================================================================ ellipsis
sec(H, "ellipsis", BP, first=101)
I("put the carrot in the pot and the potato too",
  put(O("carrot"), in_(O("pot"))), put(O("potato"), in_(DEST)),
  scene=S(o("carrot_1", 0.35, 0.2, "orange"), o("potato_1", 0.35, -0.05, "brown"), o("pot_1", 0.7, 0.0, receptacle=True)),
  out=["carrot_1", "pot_1", "potato_1", "pot_1"], note="'too' = the same destination")

sec(H, "ellipsis", CR, first=101)
I("put the red block on the tray, then the blue one next to it",
  put(O("block", c="red"), on(O("tray"))), put(O("block", c="blue"), nxt(DEST)),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, -0.05, "blue"), o("tray_1", 0.7, 0.0)),
  out=["block_1", "tray_1", "block_2", "tray_1"], note="'one' = block; next to it = next_to destination")

sec(H, "ellipsis", TC, first=101)
I("spoon in cup. fork also.", put(O("spoon"), in_(O("cup"))), put(O("fork"), in_(DEST)),
  scene=S(o("spoon_1", 0.35, 0.2), o("fork_1", 0.35, -0.05), o("cup_1", 0.7, 0.0, size=(0.09, 0.09, 0.12), receptacle=True)),
  out=["spoon_1", "cup_1", "fork_1", "cup_1"], note="'also' = too; spoon/fork 3 cm wide fit a 9 cm cup")

# ============================================================================ region
sec(H, "region", CR, first=101)
I("the cup in the center of the table", pick(O("cup"), on(T("center"))),
  scene=S(o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01), o("cup_1", 0.5, 0.05, "white"), o("cup_2", 0.15, 0.5, "white")),
  out=["cup_1"], note="table region as source: 'on' (README); cup_2 at the corner")

sec(H, "region", BP, first=101)
I("move the bowl to the front left corner of the table", put(O("bowl"), on(T("front_left"))),
  scene=S(o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01), o("bowl_1", 0.6, 0.0, "white")),
  out=["bowl_1", "defer"], note="destination region frame-dependent, no cue: robot front-left vs camera front-left differ")
I("place the mug in the middle of the table", put(O("mug"), on(T("center"))),
  scene=S(o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01), o("mug_1", 0.25, 0.4, "blue")),
  out=["mug_1", "table_1"], note="table region destination takes on; center frame-free")

sec(H, "region", NN, first=101)
I("Table right side, the banana, please take.", pick(O("banana"), on(T("right"))),
  scene=S(o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01), o("banana_1", 0.5, 0.35, "yellow"), o("banana_2", 0.5, -0.35, "yellow")),
  out=["defer"], note="Japanese topic order; right side differs robot vs camera")

# ============================================================================ part
sec(H, "part", BP, first=101)
I("open the top drawer and put the spoon inside", err=True, cls="verb-unsupported",
  note="open is unsupported and the put depends on it")
I("put the spoon in the top drawer", put(O("spoon"), in_(O("drawer", part="top drawer"))),
  scene=S(o("cabinet_1", 0.7, 0.0, size=(0.35, 0.35, 0.4)),
          o("drawer_1", 0.7, 0.0, z=0.33, part="top drawer", part_of="cabinet_1", receptacle=True),
          o("drawer_2", 0.7, 0.0, z=0.1, part="bottom drawer", part_of="cabinet_1", receptacle=True),
          o("spoon_1", 0.35, 0.1)),
  out=["spoon_1", "drawer_1"], note="part as said; parent not named")

sec(H, "part", CR, first=101)
I("the mug on the left shelf of the rack", pick(O("mug"), on(O("shelf", part="left shelf", of=O("rack")))),
  scene=S(o("rack_1", 0.6, 0.0, size=(0.5, 0.3, 0.3)),
          o("shelf_1", 0.6, 0.12, z=0.15, size=(0.24, 0.28, 0.02), part="left shelf", part_of="rack_1", receptacle=True),
          o("shelf_2", 0.6, -0.12, z=0.15, size=(0.24, 0.28, 0.02), part="right shelf", part_of="rack_1", receptacle=True),
          o("mug_1", 0.6, 0.12, "red", z=0.21), o("mug_2", 0.6, -0.12, "red", z=0.21)),
  out=["mug_1"], note="'left shelf' is a part name, not a frame word (README)")

# ============================================================================ relation
sec(H, "relation", CR, first=101)
I("the cup next to the plate", pick(O("cup"), nxt(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0, "white"), o("cup_1", 0.5, 0.15, "white"), o("cup_2", 0.5, -0.45, "white")),
  out=["cup_1"], note="cup_1 1 cm from the plate edge, cup_2 31 cm away")
I("grab the bottle by the bowl", pick(O("bottle"), near(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.2, "white"), o("bottle_1", 0.5, 0.08, "green"), o("bottle_2", 0.5, -0.35, "green")),
  out=["bottle_1"], note="'by' = near (README)")
I("the block touching the box", pick(O("block"), nxt(O("box"))),
  scene=S(o("box_1", 0.5, 0.0, "brown"), o("block_1", 0.5, 0.065, "red"), o("block_2", 0.5, -0.3, "red")),
  out=["block_1"], note="'touching' = next_to (docstring 6); block_1 flush with the box")
I("apple between the two bowls", pick(O("apple"), *between(O("bowl"), O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.25, "white"), o("bowl_2", 0.5, -0.05, "white"), o("apple_1", 0.5, 0.1, "red"),
          o("apple_2", 0.5, -0.3, "red")),
  out=["apple_1"], note="apple_1 between the bowls, apple_2 outside")

sec(H, "relation", BP, first=101)
I("move the coke can near the green apple", put(O("coke can"), near(O("apple", c="green"))),
  scene=S(o("coke-can_1", 0.35, 0.2, "red", size=(0.066, 0.066, 0.12)), o("apple_1", 0.65, -0.1, "green")),
  out=["coke-can_1", "apple_1"], note="RT-2 style move near = put near (placeable)")
I("take the pear that is closest to the bowl", pick(O("pear"), closest(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0, "white"), o("pear_1", 0.5, 0.15, "green"), o("pear_2", 0.5, -0.35, "green")),
  out=["pear_1"], note="closest to the one bowl")

sec(H, "relation", NN, first=101)
I("Cup which is on the plate, that one take.", pick(O("cup"), on(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.15, "white"), o("cup_1", 0.5, 0.15, "blue", z=0.07), o("cup_2", 0.5, -0.2, "blue")),
  out=["cup_1"], note="Hindi-style relative + resumptive 'that one'; cup_1 stands on the plate")

# ============================================================================ attribute
sec(H, "attribute", CR, first=101)
I("the wooden spoon", pick(O("spoon", m="wood")),
  scene=S(o("spoon_1", 0.5, 0.15, material="wood"), o("spoon_2", 0.5, -0.1, material="metal")),
  out=["spoon_1"], note="wooden = material wood (README)")
I("the large white plate", pick(O("plate", c="white", s="large")),
  scene=S(o("plate_1", 0.5, 0.25, "white", size_attr="large", size=(0.26, 0.26, 0.02)),
          o("plate_2", 0.5, -0.05, "white", size_attr="small", size=(0.15, 0.15, 0.02)),
          o("plate_3", 0.5, -0.3, "blue", size_attr="large", size=(0.26, 0.26, 0.02))),
  out=["plate_1"], note="colour + size word: both stated by the detector")
I("pink cup", pick(O("cup", c="pink")),
  scene=S(o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, 0.0, "white"), o("cup_3", 0.5, -0.2, "white")),
  out=["defer"], note="no pink cup: missing-target question")

sec(H, "attribute", NN, first=101)
I("Please pick the glass cup, not plastic.", pick(O("cup", m="glass", ex=[X(m="plastic")])),
  scene=S(o("cup_1", 0.5, 0.2, material="glass"), o("cup_2", 0.5, -0.1, material="plastic")),
  out=["cup_1"], note="material before the noun (README: glass = material); exclusion restates it")

sec(H, "attribute", TC, first=101)
I("small bowl onto big plate", put(O("bowl", s="small"), on(O("plate", s="large"))),
  scene=S(o("bowl_1", 0.35, 0.2, size_attr="small", size=(0.1, 0.1, 0.05)), o("bowl_2", 0.35, -0.05, size_attr="large", size=(0.18, 0.18, 0.08)),
          o("plate_1", 0.7, 0.2, size_attr="large", size=(0.26, 0.26, 0.02)), o("plate_2", 0.7, -0.15, size_attr="small", size=(0.15, 0.15, 0.02))),
  out=["bowl_1", "plate_1"], note="size words stated by the detector; 10 cm bowl on a 26 cm plate")
