"""Heldout7 split (session 6, the untouched fresh split), part D (author F11, ids 101-199 of
each class; F10 writes parts A-C, ids 001-099). Part D is the ``crowd-4`` voice: crowd-written
referring descriptions of one object among look-alikes on a table, written for someone else
(RefCOCO-style but longer and messier: missing apostrophes, run-ons, ordinals, colours,
relations, second thoughts). Parts E and F are ``benchmark-paraphrase-6`` (manipulation
benchmark task language reworded by hand), ``non-native-3`` and ``rambling``.

Every expected program is written by hand from the schema's meaning (``language/query.py``)
and data/corpus/README.md's conventions, never from a parser run; the author never ran the
parser, the grounder or a bench on these items and read no other items file's sentences.
Scene frames as in kit.py: robot left = +y, front = nearer the robot (small x); the standard
camera stands across the table (its left = -y). With no cue, a directional word is read in
every frame the scene offers: a scene with the camera whose frames disagree defers; scenes
meant to execute a directional word without a cue have no camera (``cam=False``). A scene
with a table region holds a ``table_1`` object (top at z = 0). Any primitive with an
unparsed span defers (reason ``unparsed-words``).

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- Crowd descriptions with no verb are a pick (README: a bare referring phrase). A trailing
  "its the X one" / "the one that is X" restating the head adds its modifiers to the one
  phrase (README: a clumsy restated head is one phrase with the union of its modifiers).
- "from where im sitting" / "on my end" = cue ``user`` like "from where I'm standing".
- Benchmark object names stay whole as said ("alphabet soup", "black bowl" is a bowl with a
  colour, "cream cheese box", "wine rack", "cutting board"); a benchmark's CamelCase or
  underscore name ("butter_dish") is read as its words ("butter dish").
- A learner's article drop or plural slip does not change the program: "put cup in bowl" =
  put the cup in the bowl; "the two cup" = count 2; "take all block" = count all. A wrong
  preposition for a destination is read by the landmark's kind (README): "put it at the
  basket" = in a container, "put on the tray" = on a support.
- Rambling restarts: a sentence broken off and restarted ("can you take the, okay, take
  the blue mug") keeps only the restarted request; asides that name no object and give no
  constraint ("it's been a long day", "don't ask why") are fillers, consumed. An aside that
  states a condition or a purpose of the object the program cannot carry ("the one I was
  drinking from") is reported from its first content word. Fillers of this kind used here:
  "where was I", "what's it called", "no rush", "whenever you're ready", "nothing fancy",
  "it's been a long day honestly", "and this is kind of a weird one", "I always mix that
  up"; hedges "I think", "I guess", "maybe", "I was thinking". A word search settling on a
  name ("the stapler thing, yeah, the stapler") is the settled name.
- A frame corrected in passing ("on my left, well, your left actually") is a correction:
  only the later cue holds (robot here), no frame conflict. Two cues stated together for
  one word ("left from my side and left from the robots side too") are a frame conflict.
- Learner forms: "X of plastic" = plastic X (material); "more big than" = larger than;
  "more big" / "the smaller X" without "than" = the size superlative over the candidates;
  "near of" / "behind of" / "on left of" = near / behind / left of; "the X of middle" = in
  the middle; "the singular slip 'scissor'" = scissors (corrected like a typo); request
  frames "you can", "can you to", "I need that you", "I want"; "give me" at the end of an
  object-first sentence is the pick.
- Verbs: "lift X onto Y", "get X into Y", "slip X into Y", "set X down on / beside Y",
  "drop X in Y" = put; "beside" = next_to. "you've got the X now, put it on Y" = the held X:
  only a place. "pick it" / "hand it over" after the phrase name the same object (one pick).
- "the front X" = frontmost like "the left X"; "the X, the one by the Y" on a destination:
  the Y relates to that destination anchor (``relates`` = its index).
- "both of those" after a coordinated list restates the conjuncts (no count).
- "one X in A and the other X in B" with two identical X defers, like the lead's rule for
  "one of the two X ... the other X". A count the scene does not hold ("the three blocks"
  with two) defers.
"""

from build import I, sec
from kit import *

H = "heldout7"
TB = o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01)

# ------------------------------------------------------------------ ordinal
sec(H, "ordinal", "crowd-4", first=101)
I("the mug thats second from the right", pick(O("mug"), af=[("rightmost", 2)]),
  scene=S(*row("mug", 4, colors=["white"] * 4), cam=False), out=["mug_3"],
  note="four white mugs in a row, no camera: rightmost is mug_4, the second from the right mug_3")
I("3rd glass counting from the left",
  pick(O("glass"), af=[("leftmost", 3)]),
  scene=S(*row("glass", 4), cam=False), out=["glass_3"],
  note="four glasses in a row, no camera: third from the left (robot frame) is glass_3")
I("from where im sitting its the second jar from the left", pick(O("jar"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("jar", 4), user=True), out=["jar_3"],
  note="user across the table: user left = robot right (-y), so the user's leftmost is jar_4, second jar_3")
I("the second red mug from the left",
  pick(O("mug", "red"), af=[("leftmost", 2)]),
  scene=S(*row("mug", 4, colors=["red", "blue", "red", "red"]), cam=False), out=["mug_3"],
  note="the red mugs are mug_1, mug_3, mug_4 from the left; the second red one is mug_3")
I("second plate from the left", pick(O("plate"), af=[("leftmost", 2)]),
  scene=S(*row("plate", 4, dy=-0.22, y0=0.33)), out=["defer"],
  note="no cue and the camera is there: robot frame gives plate_2, camera frame (left = -y) gives plate_3, so it must clarify")
I("the very last spoon on the right", pick(O("spoon"), af=["rightmost"]),
  scene=S(*row("spoon", 3), cam=False), out=["spoon_3"],
  note="'the last X on the right' = rightmost; robot frame only: spoon_3")

# ------------------------------------------------------------------ superlative
sec(H, "superlative", "crowd-4", first=101)
I("the biggest of the white bowls, not the black one",
  pick(O("bowl", "white", ex=[X("black")]), af=["largest"]),
  scene=S(o("bowl_1", 0.5, 0.25, "white"), o("bowl_2", 0.5, 0.0, "white", size=(0.18, 0.18, 0.07)),
          o("bowl_3", 0.5, -0.28, "black", size=(0.24, 0.24, 0.09))), out=["bowl_2"],
  note="bowl_3 is the largest bowl but black; among the white bowls bowl_2 is the larger")
I("tiniest cup out of the three", pick(O("cup"), af=["smallest"]),
  scene=S(o("cup_1", 0.5, 0.25, size=(0.08, 0.08, 0.1)), o("cup_2", 0.5, 0.0, size=(0.05, 0.05, 0.06)),
          o("cup_3", 0.5, -0.25, size=(0.1, 0.1, 0.12))), out=["cup_2"],
  note="'out of the three' restates the candidates (no count); cup_2 has the smallest box")
I("the bottle that is the tallest one", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.55, 0.2, "green", size=(0.07, 0.07, 0.18)),
          o("bottle_2", 0.55, -0.05, "green", size=(0.07, 0.07, 0.3)),
          o("bottle_3", 0.55, -0.3, "clear", size=(0.08, 0.08, 0.22))), out=["bottle_2"],
  note="bottle_2 is 30 cm, the others 18 and 22 cm")
I("cup closest to the laptop", pick(O("cup"), closest(O("laptop"))),
  scene=S(o("laptop_1", 0.6, -0.3, size=(0.33, 0.23, 0.02)), o("cup_1", 0.5, -0.05, "white"),
          o("cup_2", 0.45, 0.25, "white"), o("cup_3", 0.75, 0.1, "white")), out=["cup_1"],
  note="three white cups: cup_1 is 0.27 m from the laptop, cup_3 0.44 m, cup_2 0.56 m")
I("the glass furthest from the sink",
  pick(O("glass"), farthest(O("sink"))),
  scene=S(o("sink_1", 0.7, 0.35, size=(0.4, 0.35, 0.15)), o("glass_1", 0.5, 0.05), o("glass_2", 0.4, -0.35),
          o("glass_3", 0.6, -0.1)), out=["glass_2"],
  note="furthest = farthest; glass_2 is farthest from the sink")
I("the smallest pot", pick(O("pot"), af=["smallest"]),
  scene=S(o("pot_1", 0.55, 0.2, size=(0.24, 0.24, 0.14)), o("pot_2", 0.55, -0.2, size=(0.16, 0.16, 0.1))),
  out=["pot_2"], note="two pots, pot_2 is the smaller")

# ------------------------------------------------------------------ middle
sec(H, "middle", "crowd-4", first=101)
I("the middle one of the 3 red mugs", pick(O("mug", "red"), af=["middle"]),
  scene=S(*row("mug", 3, colors=["red"] * 3), o("mug_4", 0.75, 0.0, "blue")), out=["mug_2"],
  note="'of the 3' restates the candidates; the red mugs stand in a row along y, the middle one is mug_2 in every frame")
I("bowl in the middle", pick(O("bowl"), af=["middle"]),
  scene=S(*row("bowl", 3, colors=["white"] * 3)), out=["bowl_2"],
  note="three white bowls in a row: the middle one is bowl_2 whichever side you look from")
I("centre plate please", pick(O("plate"), af=["center"]),
  scene=S(*row("plate", 3, dy=-0.25, y0=0.25)), out=["plate_2"],
  note="'the center X' = anchor-free center; plate_2 sits in the centre of the plates")

# ------------------------------------------------------------------ negation
sec(H, "negation", "crowd-4", first=101)
I("the mug that is NOT on the coaster", pick(O("mug"), on(O("coaster"), neg=True)),
  scene=S(o("coaster_1", 0.5, 0.2, size=(0.1, 0.1, 0.01), z=0.005), o("mug_1", 0.5, 0.2, "white", z=0.06),
          o("mug_2", 0.5, -0.2, "white")), out=["mug_2"],
  note="two white mugs; mug_1 stands on the coaster, so the one not on it is mug_2")
I("lemon that isnt in the bowl", pick(O("lemon"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2), o("lemon_1", 0.5, 0.2, z=0.035), o("lemon_2", 0.45, -0.2)), out=["lemon_2"],
  note="lemon_1 lies in the bowl; lemon_2 does not")
I("the cup thats not next to the plate",
  pick(O("cup"), nxt(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.3), o("cup_1", 0.5, 0.14, "white"), o("cup_2", 0.5, -0.3, "white")), out=["cup_2"],
  note="cup_1 stands next to the plate, cup_2 does not")

# ------------------------------------------------------------------ exclusion
sec(H, "exclusion", "crowd-4", first=101)
I("not the blue cup, the red cup", pick(O("cup", "red", ex=[O("cup", "blue")])),
  scene=S(o("cup_1", 0.5, 0.2, "blue"), o("cup_2", 0.5, -0.2, "red")), out=["cup_2"],
  note="'not the blue band, the green band' form: one phrase, the exclude entry keeps its noun; one red cup")
I("any of the apples except the green one", pick(O("apple", ex=[X("green")])),
  scene=S(o("apple_1", 0.5, 0.2, "green"), o("apple_2", 0.5, -0.15, "red"), o("apple_3", 0.7, 0.0, "green")),
  out=["apple_2"], note="'any of the Xs' is one X; apple_2 is the only apple that is not green")
I("the cup but not the paper one", pick(O("cup", ex=[X(m="paper")])),
  scene=S(o("cup_1", 0.5, 0.2, "white", material="paper"), o("cup_2", 0.5, -0.2, "white", material="ceramic")),
  out=["cup_2"], note="two white cups, cup_1 is paper; the other is cup_2")
I("whichever knife isnt the big one", pick(O("knife", ex=[X(s="large")])),
  scene=S(o("knife_1", 0.5, 0.2, size_attr="large", size=(0.3, 0.04, 0.02)), o("knife_2", 0.5, -0.1, size_attr="small")),
  out=["knife_2"], note="'whichever X isnt the big one' excludes the large knife; knife_2 remains")

# ------------------------------------------------------------------ other
sec(H, "other", "crowd-4", first=101)
I("the green block goes on the tray and the other block goes in the basket",
  put(O("block", "green"), on(O("tray"))), put(O("block", other=True), in_(O("basket"))),
  scene=S(o("block_1", 0.45, 0.15, "green"), o("block_2", 0.45, -0.15, "blue"), o("tray_1", 0.7, 0.3),
          o("basket_1", 0.7, -0.3, receptacle=True)), out=["block_1", "tray_1", "block_2", "basket_1"],
  note="'X goes on Y' = put; 'the other block' is not the green one picked first: block_2")
I("the spoon on the plate goes in the mug, the other spoon on the napkin",
  put(O("spoon"), in_(O("mug")), on(O("plate"))), put(O("spoon", other=True), on(O("napkin"))),
  scene=S(o("plate_1", 0.45, 0.25), o("spoon_1", 0.45, 0.25, z=0.03), o("spoon_2", 0.45, -0.1),
          o("mug_1", 0.7, 0.2, receptacle=True), o("napkin_1", 0.7, -0.3, size=(0.2, 0.2, 0.005), receptacle=True)),
  out=["spoon_1", "mug_1", "spoon_2", "napkin_1"],
  note="spoon_1 lies on the plate and goes in the mug; 'the other spoon' is spoon_2, put on the napkin")

# ------------------------------------------------------------------ correction
sec(H, "correction", "crowd-4", first=101)
I("the left bowl, no sorry the right bowl", pick(O("bowl"), af=["rightmost"]),
  scene=S(o("bowl_1", 0.5, 0.25, "white"), o("bowl_2", 0.5, -0.25, "white"), cam=False), out=["bowl_2"],
  note="the correction replaces 'the left bowl'; robot frame only: the right bowl is bowl_2")
I("the red jar, wait no, the glass jar", pick(O("jar", m="glass")),
  scene=S(o("jar_1", 0.5, 0.2, "red", material="plastic"), o("jar_2", 0.5, -0.2, material="glass")), out=["jar_2"],
  note="the red jar is retracted; the one glass jar is jar_2")
I("third cup from the right, actually make it the fourth",
  pick(O("cup"), af=[("rightmost", 4)]),
  scene=S(*row("cup", 5, dy=-0.15, y0=0.3), cam=False), out=["cup_2"],
  note="the restated word replaces 'third': fourth from the right of five (robot frame) is cup_2")

# ------------------------------------------------------------------ relation
sec(H, "relation", "crowd-4", first=101)
I("spoon next to the white bowl", pick(O("spoon"), nxt(O("bowl", "white"))),
  scene=S(o("bowl_1", 0.5, 0.25, "white"), o("bowl_2", 0.5, -0.25, "black"), o("spoon_1", 0.5, 0.1),
          o("spoon_2", 0.5, -0.4)), out=["spoon_1"],
  note="spoon_1 lies beside the white bowl, spoon_2 beside the black one")
I("the glass behind the teapot", pick(O("glass"), behind(O("teapot"))),
  scene=S(o("teapot_1", 0.45, 0.0, size=(0.15, 0.12, 0.14)), o("glass_1", 0.7, 0.0), o("glass_2", 0.45, -0.3),
          cam=False), out=["glass_1"],
  note="no camera: behind = farther from the robot, glass_1 stands behind the teapot")
I("the marker lying between the stapler and the notebook",
  pick(O("marker"), *between(O("stapler"), O("notebook"))),
  scene=S(o("stapler_1", 0.5, 0.3, size=(0.15, 0.04, 0.05)), o("notebook_1", 0.5, -0.1, size=(0.2, 0.15, 0.02)),
          o("marker_1", 0.5, 0.1), o("marker_2", 0.5, -0.35)), out=["marker_1"],
  note="marker_1 lies between the stapler and the notebook; marker_2 is off to the side")
I("apple on the small plate", pick(O("apple"), on(O("plate", s="small"))),
  scene=S(o("plate_1", 0.5, 0.25, size=(0.15, 0.15, 0.02), size_attr="small"),
          o("plate_2", 0.5, -0.2, size=(0.26, 0.26, 0.02), size_attr="large"),
          o("apple_1", 0.5, 0.25, z=0.06), o("apple_2", 0.5, -0.2, z=0.06)), out=["apple_1"],
  note="one apple on each plate; the small plate holds apple_1")
I("the can in front of the cereal box from the robots point of view",
  pick(O("can"), front(O("cereal box")), cue="robot"),
  scene=S(o("cereal-box_1", 0.6, 0.1, size=(0.2, 0.07, 0.28)), o("can_1", 0.42, 0.1), o("can_2", 0.75, -0.2)),
  out=["can_1"],
  note="cue robot; in front = nearer the robot: can_1 stands in front of the box, can_2 behind and aside")

# ------------------------------------------------------------------ attribute
sec(H, "attribute", "crowd-4", first=101)
I("the wooden spoon not the metal ones", pick(O("spoon", m="wood", ex=[X(m="metal")])),
  scene=S(o("spoon_1", 0.5, 0.2, material="metal"), o("spoon_2", 0.5, 0.0, material="wood"),
          o("spoon_3", 0.5, -0.2, material="metal")), out=["spoon_2"],
  note="one wooden spoon among metal ones")
I("big grey mug", pick(O("mug", "gray", "large")),
  scene=S(o("mug_1", 0.5, 0.2, "gray", size_attr="large", size=(0.12, 0.12, 0.13)),
          o("mug_2", 0.5, -0.2, "gray", size_attr="small")), out=["mug_1"],
  note="grey -> gray, big -> large; two gray mugs, mug_1 is the large one")
I("the pinkish cup", pick(O("cup", "pink")),
  scene=S(o("cup_1", 0.5, 0.2, "pink"), o("cup_2", 0.5, -0.2, "white")), out=["cup_1"],
  note="a hedged colour is the colour (README: bluish = blue)")
I("the black plastic bowl", pick(O("bowl", "black", m="plastic")),
  scene=S(o("bowl_1", 0.5, 0.25, "black", material="ceramic"), o("bowl_2", 0.5, 0.0, "black", material="plastic"),
          o("bowl_3", 0.5, -0.25, "white", material="plastic")), out=["bowl_2"],
  note="two black bowls and two plastic bowls; only bowl_2 is both")

# ------------------------------------------------------------------ typo
sec(H, "typo", "crowd-4", first=101)
I("the scond bowl from teh left", pick(O("bowl"), af=[("leftmost", 2)]),
  scene=S(*row("bowl", 3), cam=False), out=["bowl_2"],
  note="typos corrected (second, the); robot frame only: bowl_2")
I("yelow mug by the keybaord", pick(O("mug", "yellow"), near(O("keyboard"))),
  scene=S(o("keyboard_1", 0.55, -0.2, size=(0.44, 0.14, 0.03)), o("mug_1", 0.55, 0.0, "yellow"),
          o("mug_2", 0.7, 0.45, "yellow"), o("mug_3", 0.4, -0.1, "red")), out=["mug_1"],
  note="yellow / keyboard corrected; 'by' = near; two yellow mugs, mug_1 is by the keyboard")

# ------------------------------------------------------------------ plural
sec(H, "plural", "crowd-4", first=101)
I("both of the orange mugs", pick(O("mug", "orange", n=2)),
  scene=S(o("mug_1", 0.5, 0.25, "orange"), o("mug_2", 0.5, 0.0, "orange"), o("mug_3", 0.5, -0.25, "white")),
  out=[["mug_1", "mug_2"], "defer"],
  note="both = count 2; one gripper, no place: the second member waits (defer)")
I("all the blocks except the yellow one into the tray",
  put(O("block", n="all", ex=[X("yellow")]), on(O("tray"))),
  scene=S(o("block_1", 0.45, 0.2, "red"), o("block_2", 0.45, 0.0, "yellow"), o("block_3", 0.45, -0.2, "blue"),
          o("tray_1", 0.75, 0.0)), out=[["block_1", "block_3"], "tray_1", ["block_1", "block_3"], "tray_1"],
  note="'into' a tray (a support) = on; the non-yellow blocks block_1 and block_3 each go to the tray")

# ------------------------------------------------------------------ comparative
sec(H, "comparative", "crowd-4", first=101)
I("the box thats bigger than the toaster", pick(O("box"), A("larger_than", O("toaster"))),
  scene=S(o("toaster_1", 0.6, 0.3, size=(0.28, 0.16, 0.2)), o("box_1", 0.5, 0.0, size=(0.1, 0.08, 0.1)),
          o("box_2", 0.5, -0.3, size=(0.35, 0.25, 0.3))), out=["box_2"],
  note="box_2 has a larger box than the toaster, box_1 a smaller one")
I("the glass that is smaller than the jug", pick(O("glass"), A("smaller_than", O("jug"))),
  scene=S(o("jug_1", 0.6, 0.3, size=(0.1, 0.1, 0.16)), o("glass_1", 0.5, 0.0, size=(0.12, 0.12, 0.22)),
          o("glass_2", 0.5, -0.25, size=(0.06, 0.06, 0.1))), out=["glass_2"],
  note="glass_1 is larger than the jug, glass_2 smaller")

# ------------------------------------------------------------------ cue-scope / frame-conflict
sec(H, "cue-scope", "crowd-4", first=101)
I("from my side: take the left cup and put it on the right plate",
  pick(O("cup"), af=["leftmost"], cue="user"), place(HELD, on(O("plate")), af=["rightmost"], cue="user"),
  scene=S(o("cup_1", 0.4, 0.2), o("cup_2", 0.4, -0.2), o("plate_1", 0.7, 0.3), o("plate_2", 0.7, -0.3), user=True),
  out=["cup_2", "plate_1"],
  note="the user cue at the start covers both primitives; user across: left = -y (cup_2), right = +y (plate_1)")
sec(H, "frame-conflict", "crowd-4", first=101)
I("the bowl thats on the left from my side and on the left from the robots side too",
  pick(O("bowl"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(o("bowl_1", 0.5, 0.25), o("bowl_2", 0.5, -0.25), user=True), out=["defer"],
  note="two frames stated for one left, and they disagree here: frame conflict, clarify")

# ------------------------------------------------------------------ region / part
sec(H, "region", "crowd-4", first=101)
I("the cup on the right side of the table", pick(O("cup"), on(T("right"))),
  scene=S(TB, o("cup_1", 0.5, 0.3, "white"), o("cup_2", 0.5, -0.3, "white"), cam=False), out=["cup_2"],
  note="table region as a source takes 'on'; robot frame only: the right half (-y) holds cup_2")
I("plate in the back left corner of the table", pick(O("plate"), on(T("back_left"))),
  scene=S(TB, o("plate_1", 0.8, 0.4), o("plate_2", 0.25, 0.4), o("plate_3", 0.8, -0.4), cam=False),
  out=["plate_1"], note="robot frame only: back = far x, left = +y; plate_1 is in the back-left quadrant")
sec(H, "part", "crowd-4", first=101)
I("the cup sitting on the top shelf of the rack", pick(O("cup"), on(O("shelf", part="top shelf", of=O("rack")))),
  scene=S(o("rack_1", 0.7, 0.0, size=(0.3, 0.5, 0.4), z=0.2),
          o("shelf_top", 0.7, 0.0, cat="shelf", size=(0.3, 0.5, 0.02), z=0.39, part_of="rack_1", part="top shelf"),
          o("shelf_bottom", 0.7, 0.0, cat="shelf", size=(0.3, 0.5, 0.02), z=0.19, part_of="rack_1",
            part="bottom shelf"),
          o("cup_1", 0.7, 0.1, z=0.45), o("cup_2", 0.7, -0.1, z=0.25)), out=["cup_1"],
  note="'sitting on' = on; cup_1 stands on the top shelf (top at 0.40 m), cup_2 on the bottom shelf")

# ------------------------------------------------------------------ unparsed
sec(H, "unparsed", "crowd-4", first=101)
I("the mug thats 2nd from the right with the little chip",
  pick(O("mug"), af=[("rightmost", 2)], un=["little chip"]),
  scene=S(*row("mug", 4), cam=False), out=["defer"],
  note="'with the little chip' is a condition the program cannot carry: reported, so it does not execute")
I("the cup with coffee still in it", pick(O("cup"), un=["coffee still in it"]),
  scene=S(o("cup_1", 0.5, 0.2), o("cup_2", 0.5, -0.2)), out=["defer"],
  note="contents are reported: unparsed words, clarify")
I("chipped plate on the left", pick(O("plate"), af=["leftmost"], un=["chipped"]),
  scene=S(*row("plate", 2, dy=-0.5, y0=0.25), cam=False), out=["defer"],
  note="condition word 'chipped' has no slot (README): reported")
I("the glass the kid was drinking out of", pick(O("glass"), un=["kid was drinking out of"]),
  scene=S(o("glass_1", 0.5, 0.2), o("glass_2", 0.5, -0.2)), out=["defer"],
  note="who used it earlier is a relative clause the program cannot carry: reported from its first content word")

# ------------------------------------------------------------------ multiword
sec(H, "multiword", "crowd-4", first=101)
I("the water bottle closest to the fruit bowl", pick(O("water bottle"), closest(O("fruit bowl"))),
  scene=S(o("fruit-bowl_1", 0.6, 0.3, size=(0.25, 0.25, 0.1)), o("water-bottle_1", 0.55, 0.05, size=(0.07, 0.07, 0.24)),
          o("water-bottle_2", 0.45, -0.35, size=(0.07, 0.07, 0.24))), out=["water-bottle_1"],
  note="both names stay whole; water-bottle_1 is nearer the fruit bowl")
I("the coffee mug on the far left", pick(O("coffee mug"), af=["leftmost"]),
  scene=S(*row("coffee mug", 3), cam=False), out=["coffee-mug_1"],
  note="'far left' = leftmost; robot frame only: coffee-mug_1")

# ------------------------------------------------------------------ plain
sec(H, "plain", "crowd-4", first=101)
I("the stapler", pick(O("stapler")),
  scene=S(o("stapler_1", 0.5, 0.1, size=(0.15, 0.04, 0.05)), o("tape_1", 0.5, -0.2)), out=["stapler_1"],
  note="one stapler on the table")
I("red apple", pick(O("apple", "red")),
  scene=S(o("apple_1", 0.5, 0.2, "red"), o("apple_2", 0.5, -0.2, "green")), out=["apple_1"],
  note="two apples, one red")
I("the banana", pick(O("banana")),
  scene=S(o("banana_1", 0.5, 0.2), o("banana_2", 0.5, -0.2)), out=["defer"],
  note="two bananas and nothing tells them apart: clarify")
I("the green cup on the tray", pick(O("cup", "green"), on(O("tray"))),
  scene=S(o("tray_1", 0.55, 0.2), o("cup_1", 0.55, 0.2, "green", z=0.08), o("cup_2", 0.5, -0.25, "green")),
  out=["cup_1"], note="two green cups; cup_1 stands on the tray")
I("the scissors", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.1), o("pen_1", 0.5, -0.2)), out=["scissors_1"],
  note="scissors is one object (no count); there is one pair")
I("small blue block", pick(O("block", "blue", "small")),
  scene=S(o("block_1", 0.5, 0.2, "blue", size_attr="small"), o("block_2", 0.5, 0.0, "blue", size_attr="large",
                                                               size=(0.08, 0.08, 0.08)),
          o("block_3", 0.5, -0.2, "red", size_attr="small")), out=["block_1"],
  note="two blue blocks, one small")
