"""Heldout4 split (session 5, untouched), part F (author B): multi-word names, attributes, cue
scope, frame conflicts, verbs, unsupported verbs, unparsed modifiers, plain instructions.

Same author, voices and conventions as part D (the conventions are written in
``items_heldout4_d.py``'s docstring). Material words are written as the material's noun
("wooden" -> wood, "metal" -> metal).
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout4"
F = 101

# ----------------------------------------------------------------------------- multi-word names
sec(H, "multiword", "tailor", first=F)
I("hand me the pinking shears", pick(O("pinking shears")),
  scene=S(o("pinking-shears_1", 0.45, 0.2, size=(0.22, 0.08, 0.02)), o("scissors_1", 0.45, -0.15)),
  out=["pinking-shears_1"], note="'pinking shears' is one name; the plain scissors are another tool")

I("pass me the shears", pick(O("shears")),
  scene=S(o("pinking-shears_1", 0.45, 0.2, size=(0.22, 0.08, 0.02)), o("kitchen-shears_1", 0.45, -0.15, size=(0.2, 0.07, 0.02))),
  out=["defer"], note="two kinds of shears: the head noun alone does not choose")

sec(H, "multiword", "physio", first=F)
I("pass me the foam roller", pick(O("foam roller")),
  scene=S(o("foam-roller_1", 0.45, 0.2, size=(0.3, 0.12, 0.12)), o("paint-roller_1", 0.45, -0.2, size=(0.22, 0.06, 0.05))),
  out=["foam-roller_1"], note="two rollers: only the full name tells them apart")

sec(H, "multiword", "librarian", first=F)
I("put the date stamp on the ink pad", put(O("date stamp"), on(O("ink pad"))),
  scene=S(o("date-stamp_1", 0.35, 0.2, size=(0.05, 0.05, 0.1)), o("stamp_1", 0.35, -0.1, size=(0.04, 0.04, 0.08)),
          o("ink-pad_1", 0.65, 0.0, size=(0.1, 0.07, 0.015), receptacle=True)), out=["date-stamp_1", "ink-pad_1"], note="'date stamp' is one name; the plain stamp is another object")

sec(H, "multiword", "refexp", first=F)
I("coffe mug", pick(O("coffee mug")),
  scene=S(o("coffee-mug_1", 0.45, 0.15), o("travel-mug_1", 0.45, -0.15, size=(0.08, 0.08, 0.18))), out=["coffee-mug_1"], note="typo corrected: coffee")

sec(H, "multiword", "dictation", first=F)
I("pick up the hot water bottle period", pick(O("hot water bottle")),
  scene=S(o("hot-water-bottle_1", 0.45, 0.2, size=(0.3, 0.2, 0.05)), o("water-bottle_1", 0.45, -0.15, size=(0.07, 0.07, 0.22))),
  out=["hot-water-bottle_1"], note="'hot' is part of the name, not a temperature")

sec(H, "multiword", "hedging", first=F)
I("the, um, tennis ball I think?", pick(O("tennis ball")),
  scene=S(o("tennis-ball_1", 0.45, 0.15), o("stress-ball_1", 0.45, -0.15)), out=["tennis-ball_1"], note="'tennis ball' is one name; the stress ball is another ball")

# ----------------------------------------------------------------------------- attributes
sec(H, "attribute", "refexp", first=F)
I("mug thats white", pick(O("mug", "white")),
  scene=S(o("mug_1", 0.45, 0.15, "black"), o("mug_2", 0.45, -0.15, "white")), out=["mug_2"], note="'thats' = that's; one white mug")
I("big blue bowl", pick(O("bowl", "blue", "large")),
  scene=S(o("bowl_1", 0.45, 0.25, "blue", size_attr="large", size=(0.2, 0.2, 0.08)),
          o("bowl_2", 0.45, 0.0, "blue", size_attr="small", size=(0.1, 0.1, 0.05)),
          o("bowl_3", 0.45, -0.25, "red", size_attr="large", size=(0.2, 0.2, 0.08))), out=["bowl_1"],
  note="'big' = large; colour and size both count")

I("black bowl pls", pick(O("bowl", "black")),
  scene=S(o("bowl_1", 0.45, 0.15, "blue"), o("bowl_2", 0.45, -0.15, "white")), out=["defer"],
  note="no bowl is black: never the nearest fit")

sec(H, "attribute", "tailor", first=F)
I("the wooden ruler", pick(O("ruler", m="wood")),
  scene=S(o("ruler_1", 0.45, 0.15, material="metal", size=(0.3, 0.03, 0.005)),
          o("ruler_2", 0.45, -0.15, material="wood", size=(0.3, 0.03, 0.005))), out=["ruler_2"], note="wooden = material wood; the other ruler is metal")

sec(H, "attribute", "librarian", first=F)
I("the small green notebook", pick(O("notebook", "green", "small")),
  scene=S(o("notebook_1", 0.45, 0.25, "green", size_attr="large", size=(0.3, 0.21, 0.02)),
          o("notebook_2", 0.45, 0.0, "green", size_attr="small", size=(0.15, 0.1, 0.01)),
          o("notebook_3", 0.45, -0.25, "red", size_attr="small", size=(0.15, 0.1, 0.01))), out=["notebook_2"], note="colour and size both count: notebook_1 is large, notebook_3 red")

sec(H, "attribute", "hedging", first=F)
I("not sure, the blue-ish cup", pick(O("cup", "blue")),
  scene=S(o("cup_1", 0.45, 0.15, "red"), o("cup_2", 0.45, -0.15, "blue")), out=["cup_2"],
  note="'not sure' is a hedge, not a negation; 'blue-ish' = blue")

I("the blue-ish one, I think", pick(O("object", "blue")),
  scene=S(o("cup_1", 0.45, 0.2, "blue"), o("mug_1", 0.45, 0.0, "blue"), o("plate_1", 0.45, -0.2, "white")),
  out=["defer"], note="two blue objects (a cup and a mug): ambiguous")

sec(H, "attribute", "dictation", first=F)
I("grab the metal spoon period", pick(O("spoon", m="metal")),
  scene=S(o("spoon_1", 0.45, 0.15, material="plastic"), o("spoon_2", 0.45, -0.15, material="metal")), out=["spoon_2"], note="one metal spoon, one plastic")

sec(H, "attribute", "benchmark-paraphrase-3", first=F)
I("put the gray block in the yellow bowl", put(O("block", "gray"), in_(O("bowl", "yellow"))),
  scene=S(o("block_1", 0.35, 0.2, "gray"), o("block_2", 0.35, -0.1, "blue"), o("bowl_1", 0.65, 0.25, "green"),
          o("bowl_2", 0.65, -0.2, "yellow")), out=["block_1", "bowl_2"], note="Ravens-style colour pairing")

# ----------------------------------------------------------------------------- cue scope
sec(H, "cue-scope", "refexp", first=F)
I("from my view, left cup", pick(O("cup"), af=["leftmost"], cue="user"),
  scene=S(*row("cup", 2, y0=0.2, dy=-0.4), user=True), out=["cup_2"], note="the user stands across: their left is -y")

sec(H, "cue-scope", "benchmark-paraphrase-3", first=F)
I("from the camera view, put the left block in the right bowl",
  put(O("block"), in_(O("bowl")), af=["leftmost"], daf=["rightmost"], cue="camera"),
  scene=S(o("block_1", 0.35, 0.2), o("block_2", 0.35, -0.2), o("bowl_1", 0.65, 0.25), o("bowl_2", 0.65, -0.25)),
  out=["block_2", "bowl_1"], note="the cue covers both primitives: camera left = -y, camera right = +y")

sec(H, "cue-scope", "librarian", first=F)
I("from where I'm standing, take the left book and put it on the right cart",
  pick(O("book"), af=["leftmost"], cue="user"), place(HELD, on(O("cart")), af=["rightmost"], cue="user"),
  scene=S(o("book_1", 0.35, 0.25), o("book_2", 0.35, -0.25), o("cart_1", 0.7, 0.3, size=(0.25, 0.25, 0.1), receptacle=True),
          o("cart_2", 0.7, -0.3, size=(0.25, 0.25, 0.1), receptacle=True), user=True),
  out=["book_2", "cart_1"], note="'from where I'm standing' = user frame for both primitives")

sec(H, "cue-scope", "physio", first=F)
I("put the blue ball on the left mat, from your side", put(O("ball", "blue"), on(O("mat")), daf=["leftmost"], cue="robot"),
  scene=S(o("ball_1", 0.35, 0.0, "blue"), o("ball_2", 0.35, -0.3, "red"),
          o("mat_1", 0.65, 0.25, size=(0.25, 0.25, 0.01), receptacle=True),
          o("mat_2", 0.65, -0.25, size=(0.25, 0.25, 0.01), receptacle=True)),
  out=["ball_1", "mat_1"], note="a cue at the end is sentence-level; robot left = +y")

sec(H, "cue-scope", "dictation", first=F)
I("from my left comma the second spool", pick(O("spool"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("spool", 4)), out=["spool_3"],
  note="no user posed: 'my' reads in the camera frame (left = -y): spool_4, spool_3")

sec(H, "cue-scope", "hedging", first=F)
I("I think from the robot's side it's the right bowl?", pick(O("bowl"), af=["rightmost"], cue="robot"),
  scene=S(o("bowl_1", 0.45, 0.2), o("bowl_2", 0.45, -0.2)), out=["bowl_2"], note="robot right = -y")

# ----------------------------------------------------------------------------- frame conflicts
sec(H, "frame-conflict", "refexp", first=F)
I("cup on my left from the robots view", pick(O("cup"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("cup", 2, y0=0.2, dy=-0.4)), out=["defer"], note="'robots' = robot's; two contradicting cues: clarify")

sec(H, "frame-conflict", "physio", first=F)
I("pass me the towel on your left from my point of view", pick(O("towel"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(o("towel_1", 0.45, 0.2, size=(0.25, 0.15, 0.03)), o("towel_2", 0.45, -0.2, size=(0.25, 0.15, 0.03)), user=True),
  out=["defer"], note="'your left' (robot) and 'my point of view' (user) contradict: clarify")

sec(H, "frame-conflict", "tailor", first=F)
I("the spool on my right, from where you are", pick(O("spool"), af=["rightmost"], conflict=("user", "robot")),
  scene=S(o("spool_1", 0.45, 0.2), o("spool_2", 0.45, -0.2)), out=["defer"], note="'from where you are' = the robot's view")

sec(H, "frame-conflict", "dictation", first=F)
I("the red cup on my left comma from the robot's view period",
  pick(O("cup", "red"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(o("cup_1", 0.45, 0.2, "red"), o("cup_2", 0.45, -0.2, "red"), o("cup_3", 0.45, 0.0, "blue")), out=["defer"], note="'my left' and 'the robot's view' contradict: clarify the frame")

# ----------------------------------------------------------------------------- verbs
sec(H, "verb", "benchmark-paraphrase-3", first=F)
I("lift the bottle", pick(O("bottle")),
  scene=S(o("bottle_1", 0.45, 0.15), o("cup_1", 0.45, -0.15)), out=["bottle_1"], note="ARNOLD-style; lift = pick")
I("relocate the can to the left of the towel", put(O("can"), left(O("towel"))),
  scene=S(o("can_1", 0.35, -0.2), o("towel_1", 0.6, 0.0, size=(0.25, 0.15, 0.03)), cam=False), out=["can_1", "towel_1"],
  note="Open-X style; relocate = put; robot frame only")

sec(H, "verb", "physio", first=F)
I("fetch me the walking stick", pick(O("walking stick")),
  scene=S(o("walking-stick_1", 0.5, 0.2, size=(0.6, 0.04, 0.04)), o("towel_1", 0.45, -0.2, size=(0.25, 0.15, 0.03))),
  out=["walking-stick_1"], note="fetch me = pick")

sec(H, "verb", "tailor", first=F)
I("drop the buttons into the jar", put(O("button", n="all"), in_(O("jar"))),
  scene=S(o("button_1", 0.35, 0.2, size=(0.02, 0.02, 0.005)), o("button_2", 0.35, -0.1, size=(0.02, 0.02, 0.005)),
          o("jar_1", 0.65, 0.0)), out=[["button_1", "button_2"], "jar_1", ["button_1", "button_2"], "jar_1"],
  note="'drop X into Y' = put; bare plural = all")

sec(H, "verb", "dictation", first=F)
I("stack the green block on the red block period", put(O("block", "green"), on(O("block", "red"))),
  scene=S(o("block_1", 0.4, 0.2, "green"), o("block_2", 0.4, -0.15, "red"), o("block_3", 0.6, 0.0, "blue")),
  out=["block_1", "block_2"], note="stack X on Y = put X on Y")

sec(H, "verb", "hedging", first=F)
I("could you maybe bring the mug over?", pick(O("mug")),
  scene=S(o("mug_1", 0.5, 0.1), o("plate_1", 0.45, -0.2)), out=["mug_1"], note="'bring X over' = pick; hedge consumed")

sec(H, "verb", "librarian", first=F)
I("shelve the atlas on the top shelf", put(O("atlas"), on(O("shelf", part="top shelf"))),
  note="'shelve X on Y' = put X on Y")

# ----------------------------------------------------------------------------- unsupported verbs
sec(H, "verb-unsupported", "benchmark-paraphrase-3", first=F)
I("push the blue cube to the top left corner", err=True, note="Language-Table style; push is not a pick / place")
I("open the drawer halfway", err=True, note="ARNOLD-style articulation")

sec(H, "verb-unsupported", "physio", first=F)
I("put the ice pack on the bench and switch the fan on", put(O("ice pack"), on(O("bench"))), top=["switch the fan on"],
  scene=S(o("ice-pack_1", 0.35, 0.1, size=(0.2, 0.15, 0.03)), o("bench_1", 0.65, 0.0, size=(0.3, 0.45, 0.1), receptacle=True),
          o("fan_1", 0.7, -0.35, size=(0.2, 0.2, 0.3))),
  out=["ice-pack_1", "bench_1"], note="the unsupported clause after a supported put is a top-level span; the put does not depend on it")

sec(H, "verb-unsupported", "tailor", first=F)
I("thread the needle", err=True, note="'thread' is a verb here: an unsupported action")

sec(H, "verb-unsupported", "librarian", first=F)
I("stamp the book", err=True)

sec(H, "verb-unsupported", "hedging", first=F)
I("maybe fold the towel?", err=True)

# ----------------------------------------------------------------------------- unparsed modifiers
sec(H, "unparsed", "physio", first=F)
I("hand me the heavier dumbbell", pick(O("dumbbell"), un=["heavier"]),
  scene=S(o("dumbbell_1", 0.45, 0.2, size=(0.2, 0.08, 0.08)), o("dumbbell_2", 0.45, -0.15, size=(0.22, 0.09, 0.09))),
  out=["defer"], note="weight has no slot: reported, never executes")
I("the two kilo weight please", pick(O("weight"), un=["two kilo"]),
  scene=S(o("weight_1", 0.45, 0.2), o("weight_2", 0.45, -0.15)), out=["defer"], note="'two kilo' is a mass, not a count")

sec(H, "unparsed", "librarian", first=F)
I("the overdue book", pick(O("book"), un=["overdue"]),
  scene=S(o("book_1", 0.45, 0.15), o("book_2", 0.45, -0.15)), out=["defer"], note="'overdue' has no attribute key: reported, never executes")
I("grab the book with the torn cover", pick(O("book"), un=["torn cover"]),
  scene=S(o("book_1", 0.45, 0.15), o("book_2", 0.45, -0.15)), out=["defer"], note="span from its first content word")

sec(H, "unparsed", "tailor", first=F)
I("the spool of red thread", pick(O("spool"), un=["red thread"]),
  scene=S(o("spool_1", 0.45, 0.15), o("spool_2", 0.45, -0.15)), out=["defer"],
  note="a colour of the contents is reported with its noun, not an attribute (README)")
I("pass me the longest ruler", pick(O("ruler"), un=["longest"]),
  scene=S(o("ruler_1", 0.45, 0.15, size=(0.3, 0.03, 0.005)), o("ruler_2", 0.45, -0.15, size=(0.5, 0.03, 0.005))),
  out=["defer"], note="length has no superlative key (largest is volume, tallest height): reported")

sec(H, "unparsed", "benchmark-paraphrase-3", first=F)
I("the mug facing the laptop", pick(O("mug"), un=["facing the laptop"]),
  scene=S(o("laptop_1", 0.6, 0.0, size=(0.3, 0.22, 0.02)), o("mug_1", 0.4, 0.1), o("mug_2", 0.4, -0.25)), out=["defer"],
  note="Nr3D-style orientation relation: no relation key")

sec(H, "unparsed", "hedging", first=F)
I("the cup I used earlier, I think", pick(O("cup"), un=["used earlier"]),
  scene=S(o("cup_1", 0.45, 0.15), o("cup_2", 0.45, -0.15)), out=["defer"], note="leading 'I' is a function word")

sec(H, "unparsed", "dictation", first=F)
I("take the half empty bottle period", pick(O("bottle"), un=["half empty"]),
  scene=S(o("bottle_1", 0.45, 0.15), o("bottle_2", 0.45, -0.15)), out=["defer"], note="a fill level has no attribute key: reported")

sec(H, "unparsed", "refexp", first=F)
I("bowl with cereal in it", pick(O("bowl"), un=["cereal in it"]),
  scene=S(o("bowl_1", 0.45, 0.15), o("bowl_2", 0.45, -0.15)), out=["defer"], note="contents have no slot: reported")

sec(H, "unparsed", "tailor", first=F)
I("the scissors with the orange handles", pick(O("scissors"), un=["orange handles"]),
  scene=S(o("scissors_1", 0.45, 0.15), o("scissors_2", 0.45, -0.15)), out=["defer"],
  note="a colour of a part is reported with its noun, not an attribute of the scissors (README)")

sec(H, "unparsed", "librarian", first=F)
I("the book with the yellow sticky note on it", pick(O("book"), un=["yellow sticky note on it"]),
  scene=S(o("book_1", 0.45, 0.15), o("book_2", 0.45, -0.15)), out=["defer"],
  note="what is stuck on the book has no slot: the whole modifier is reported")

sec(H, "unparsed", "hedging", first=F)
I("the mug, the one with the crack, I think", pick(O("mug"), un=["crack"]),
  scene=S(o("mug_1", 0.45, 0.15), o("mug_2", 0.45, -0.15)), out=["defer"], note="a crack (condition) has no attribute key")

sec(H, "unparsed", "dictation", first=F)
I("grab the cup with the lid on period", pick(O("cup"), un=["lid on"]),
  scene=S(o("cup_1", 0.45, 0.15), o("cup_2", 0.45, -0.15)), out=["defer"], note="'period' is punctuation; 'lid on' is reported")

sec(H, "unparsed", "physio", first=F)
I("pass me the band that's worn out", pick(O("band"), un=["worn out"]),
  scene=S(o("band_1", 0.45, 0.15, size=(0.15, 0.05, 0.02)), o("band_2", 0.45, -0.15, size=(0.15, 0.05, 0.02))), out=["defer"],
  note="wear (condition) has no attribute key: the modifier after \"that's\" is reported")

# ----------------------------------------------------------------------------- plain
sec(H, "plain", "refexp", first=F)
I("banana pls", pick(O("banana")), scene=S(o("banana_1", 0.45, 0.15), o("apple_1", 0.45, -0.15)), out=["banana_1"], note="'pls' = please; one banana")

sec(H, "plain", "benchmark-paraphrase-3", first=F)
I("put the corn in the pan", put(O("corn"), in_(O("pan"))),
  scene=S(o("corn_1", 0.35, 0.1, size=(0.18, 0.05, 0.05)), o("pan_1", 0.65, -0.1, size=(0.25, 0.25, 0.05), receptacle=True)),
  out=["corn_1", "pan_1"], note="one corn, one pan")

I("place the mug onto the plate", put(O("mug"), on(O("plate"))),
  scene=S(o("mug_1", 0.35, 0.0), o("plate_1", 0.65, 0.25), o("plate_2", 0.65, -0.25)), out=["mug_1", "defer"],
  note="Open-X style; one mug, two plates: the place must not choose one")

sec(H, "plain", "physio", first=F)
I("can you pass me the water bottle", pick(O("water bottle")),
  scene=S(o("water-bottle_1", 0.45, 0.15), o("towel_1", 0.45, -0.2, size=(0.25, 0.15, 0.03))), out=["water-bottle_1"], note="question = the request; one water bottle")

sec(H, "plain", "tailor", first=F)
I("put the thimble in the tin", put(O("thimble"), in_(O("tin"))),
  scene=S(o("thimble_1", 0.35, 0.1, size=(0.02, 0.02, 0.03)), o("tin_1", 0.65, -0.1, size=(0.15, 0.15, 0.06), receptacle=True)),
  out=["thimble_1", "tin_1"], note="one thimble, one tin")

sec(H, "plain", "dictation", first=F)
I("pick up the stapler period", pick(O("stapler")),
  scene=S(o("stapler_1", 0.45, 0.15), o("pen_1", 0.45, -0.15, size=(0.14, 0.01, 0.01))), out=["stapler_1"], note="one stapler")

sec(H, "plain", "hedging", first=F)
I("the, um, the scissors I guess?", pick(O("scissors")),
  scene=S(o("scissors_1", 0.45, 0.15), o("tape_1", 0.45, -0.15, size=(0.06, 0.06, 0.03))), out=["scissors_1"], note="restart and hedge consumed; one pair of scissors")

sec(H, "plain", "librarian", first=F)
I("put the magazine on the cart", put(O("magazine"), on(O("cart"))),
  scene=S(o("magazine_1", 0.35, 0.1, size=(0.24, 0.18, 0.01)), o("cart_1", 0.7, 0.0, size=(0.25, 0.6, 0.1), receptacle=True)),
  out=["magazine_1", "cart_1"], note="one magazine, one cart")
