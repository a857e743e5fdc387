"""heldout10, part B (author F16, ids 001-099 of each class, after part A's): voices
``chemistry-class`` (a school chemistry lesson: teacher and pupils at a lab bench with
beakers, flasks, test tubes, pipettes, goggles, petri dishes, a wash bottle) and ``woodshop``
(a woodworking shop: chisels, mallets, clamps, a block plane, a try square, dowels, offcuts, a
tool chest with drawers). Conventions: ``items_heldout10_a.py``'s docstring.
"""

from build import I, sec
from kit import *
from items_heldout10_a import H, SZ, ob, sc, table

SZ.update({
    "beaker": (0.08, 0.08, 0.11), "flask": (0.1, 0.1, 0.16), "test tube": (0.02, 0.02, 0.15),
    "pipette": (0.15, 0.02, 0.02), "goggles": (0.18, 0.08, 0.06), "wash bottle": (0.07, 0.07, 0.19),
    "petri dish": (0.09, 0.09, 0.015), "stirring rod": (0.2, 0.01, 0.01), "funnel": (0.1, 0.1, 0.1),
    "graduated cylinder": (0.05, 0.05, 0.25), "sink": (0.4, 0.35, 0.15), "bin": (0.25, 0.25, 0.3),
    "bunsen burner": (0.1, 0.1, 0.15), "tongs": (0.2, 0.04, 0.02), "cabinet": (0.35, 0.3, 0.4),
    "chisel": (0.22, 0.03, 0.03), "mallet": (0.28, 0.08, 0.08), "block plane": (0.16, 0.05, 0.07),
    "clamp": (0.15, 0.06, 0.04), "try square": (0.2, 0.12, 0.02), "dowel": (0.3, 0.02, 0.02),
    "offcut": (0.2, 0.08, 0.03), "tool chest": (0.5, 0.25, 0.25), "tape measure": (0.07, 0.04, 0.07),
    "screwdriver": (0.2, 0.03, 0.03), "hammer": (0.3, 0.1, 0.04), "saw": (0.5, 0.12, 0.02),
    "pencil": (0.18, 0.01, 0.01),
})

# ============================================================ chemistry-class
SRC = "chemistry-class"

sec(H, "plain", SRC)
I("Pass me the wash bottle please",
  pick(O("wash bottle")),
  scene=sc(ob("wash-bottle_1", 0.45, 0.2), ob("bottle_1", 0.5, -0.15), ob("beaker_1", 0.65, 0.1)),
  out=["wash-bottle_1"], note="the only wash bottle; the plain bottle is another kind")
I("pop the funnel in the sink",
  put(O("funnel"), in_(O("sink"))),
  scene=sc(ob("funnel_1", 0.35, 0.25), ob("sink_1", 0.6, -0.2, rec=True)),
  out=["funnel_1", "sink_1"], note="one funnel into the sink (0.1 fits 0.35)")
I("can someone hand me the goggles",
  pick(O("goggles")),
  scene=sc(ob("goggles_1", 0.45, 0.1), ob("beaker_1", 0.55, -0.2)),
  out=["goggles_1"], note="goggles are one object; a request to the room is the pick")

sec(H, "ordinal", SRC)
I("okay everyone, I want the third test tube from the left",
  pick(O("test tube"), af=[("leftmost", 3)]),
  scene=sc(*row("test tube", 4, x=0.5, y0=0.3, dy=-0.15)),
  out=["test-tube_3"], note="robot frame only: leftmost test-tube_1 (y 0.3), the third is test-tube_3")

sec(H, "superlative", SRC)
I("the tallest flask goes on the tray",
  put(O("flask"), on(O("tray")), af=["tallest"]),
  scene=sc(ob("flask_1", 0.35, 0.25, size=(0.1, 0.1, 0.12)), ob("flask_2", 0.35, 0.0, size=(0.1, 0.1, 0.24)),
           ob("flask_3", 0.35, -0.25, size=(0.1, 0.1, 0.16)), ob("tray_1", 0.65, 0.0, rec=True)),
  out=["flask_2", "tray_1"], note="'X goes on Y' = put; flask_2 is clearly tallest")

sec(H, "middle", SRC)
I("the beaker in the middle, the one Jamal used",
  pick(O("beaker"), af=["middle"], un=["Jamal used"]),
  scene=sc(*row("beaker", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["defer"], note="who used it is a relative the program cannot carry: reported, defers")

sec(H, "negation", SRC)
I("the beaker that's not on the tray",
  pick(O("beaker"), on(O("tray"), neg=True)),
  scene=sc(ob("tray_1", 0.6, 0.15, rec=True), ob("beaker_1", 0.6, 0.15, z=0.085), ob("beaker_2", 0.35, -0.25)),
  out=["beaker_2"], note="beaker_1 stands on the tray, beaker_2 on the bench")

sec(H, "exclusion", SRC)
I("pick any pipette but not the glass one",
  pick(O("pipette", ex=[X(m="glass")])),
  scene=sc(ob("pipette_1", 0.4, 0.2, material="glass"), ob("pipette_2", 0.55, -0.15, material="plastic")),
  out=["pipette_2"], note="the glass pipette excluded")

sec(H, "attribute", SRC)
I("the small glass beaker, not the plastic ones",
  pick(O("beaker", s="small", m="glass", ex=[X(m="plastic")])),
  scene=sc(ob("beaker_1", 0.4, 0.25, material="glass", size_attr="small"),
           ob("beaker_2", 0.4, -0.05, material="glass", size_attr="large", size=(0.12, 0.12, 0.16)),
           ob("beaker_3", 0.65, 0.15, material="plastic", size_attr="small")),
  out=["beaker_1"], note="small and glass: beaker_1; the plastic one excluded anyway")

sec(H, "coordination", SRC)
I("put the pipette and the stirring rod on the tray",
  put(O("pipette"), on(O("tray"))), put(O("stirring rod"), on(O("tray"))),
  scene=sc(ob("pipette_1", 0.35, 0.25), ob("stirring-rod_1", 0.35, -0.05), ob("tray_1", 0.65, 0.05, rec=True)),
  out=["pipette_1", "tray_1", "stirring-rod_1", "tray_1"], note="two puts onto the one tray")

sec(H, "plural", SRC)
I("all the petri dishes go in the bin now",
  put(O("petri dish", n="all"), in_(O("bin"))),
  scene=sc(ob("petri-dish_1", 0.35, 0.25), ob("petri-dish_2", 0.35, 0.05), ob("bin_1", 0.65, -0.2, rec=True)),
  out=[["petri-dish_1", "petri-dish_2"], "bin_1"] * 2, note="'X go in Y' = put; both dishes; a trailing 'now' consumed")

sec(H, "pronoun", SRC)
I("pick up the tongs and put them on the tray",
  put(O("tongs"), on(O("tray"))),
  scene=sc(ob("tongs_1", 0.35, 0.2), ob("tray_1", 0.65, -0.1, rec=True)),
  out=["tongs_1", "tray_1"], note="'them' = the tongs, one object")

sec(H, "verb", SRC)
I("slide the beaker onto the tray, gently",
  put(O("beaker"), on(O("tray"))),
  scene=sc(ob("beaker_1", 0.35, 0.2), ob("tray_1", 0.65, -0.1, rec=True), ob("flask_1", 0.4, -0.3)),
  out=["beaker_1", "tray_1"], note="'slide X onto Y' = put on; 'gently' consumed")

sec(H, "verb-unsupported", SRC)
I("light the bunsen burner for me",
  err=True,
  scene=sc(ob("bunsen-burner_1", 0.5, 0.0)), out=["defer"], note="lighting is unsupported: an error")

sec(H, "politeness", SRC)
I("sorry to bother you, would you mind passing me the funnel",
  pick(O("funnel")),
  scene=sc(ob("funnel_1", 0.45, 0.2), ob("flask_1", 0.55, -0.15)),
  out=["funnel_1"], note="request frame consumed")

sec(H, "typo", SRC)
I("grab the pipete on the right",
  pick(O("pipette"), af=["rightmost"]),
  scene=sc(*row("pipette", 2, x=0.5, y0=0.2, dy=-0.4)),
  out=["pipette_2"], note="'pipete' = pipette; robot frame right = smaller y")

sec(H, "unparsed", SRC)
I("the flask with the cloudy liquid",
  pick(O("flask"), un=["cloudy liquid"]),
  scene=sc(ob("flask_1", 0.45, 0.2), ob("flask_2", 0.55, -0.15)),
  out=["defer"], note="contents described: reported, defers")

sec(H, "correction", SRC)
I("get me the beaker, wait, no, the flask",
  pick(O("flask")),
  scene=sc(ob("beaker_1", 0.45, 0.2), ob("flask_1", 0.55, -0.15)),
  out=["flask_1"], note="beaker retracted")

sec(H, "relation", SRC)
I("the test tube in front of the rack",
  pick(O("test tube"), front(O("rack"))),
  scene=sc(ob("rack_1", 0.6, 0.0), ob("test-tube_1", 0.4, 0.0), ob("test-tube_2", 0.6, 0.3)),
  out=["test-tube_1"], note="in front = nearer the robot: test-tube_1")

sec(H, "region", SRC)
I("the beaker on the left side of the bench",
  pick(O("beaker"), on(T("left"))),
  scene=sc(table(), ob("beaker_1", 0.5, 0.4), ob("beaker_2", 0.5, -0.35)),
  out=["beaker_1"], note="the bench is the work surface: its left side (robot frame) holds beaker_1")

sec(H, "part", SRC)
I("put the goggles in the top drawer of the cabinet",
  put(O("goggles"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=sc(ob("goggles_1", 0.35, 0.3), ob("cabinet_1", 0.7, -0.1, rec=False),
           ob("drawer_1", 0.5, -0.1, cat="drawer", part_of="cabinet_1", part="top drawer", z=0.3, rec=True),
           ob("drawer_2", 0.5, -0.1, cat="drawer", part_of="cabinet_1", part="bottom drawer", z=0.1, rec=True)),
  out=["goggles_1", "drawer_1"], note="the top drawer of the only cabinet; goggles (0.08) fit")

sec(H, "multiword", SRC)
I("the graduated cylinder next to the wash bottle",
  pick(O("graduated cylinder"), nxt(O("wash bottle"))),
  scene=sc(ob("graduated-cylinder_1", 0.45, 0.3), ob("wash-bottle_1", 0.45, 0.18),
           ob("graduated-cylinder_2", 0.5, -0.25), ob("bottle_1", 0.55, -0.12)),
  out=["graduated-cylinder_1"], note="beside the wash bottle; the other cylinder is beside a plain bottle")

sec(H, "comparative", SRC)
I("the beaker that's smaller than the flask",
  pick(O("beaker"), A("smaller_than", O("flask"))),
  scene=sc(ob("beaker_1", 0.4, 0.25, size=(0.06, 0.06, 0.08)), ob("beaker_2", 0.4, -0.1, size=(0.16, 0.16, 0.2)),
           ob("flask_1", 0.7, 0.05, size=(0.1, 0.1, 0.16))),
  out=["beaker_1"], note="beaker_1 is smaller than the flask, beaker_2 bigger")

sec(H, "cue-scope", SRC)
I("from my side, the flask on the far right",
  pick(O("flask"), af=["rightmost"], cue="user"),
  scene=sc(*row("flask", 3, x=0.5, y0=0.25, dy=-0.25), cam=True),
  out=["flask_1"], note="user cue with no posed user reads in the camera: its right is +y (flask_1)")

sec(H, "ellipsis", SRC)
I("test tube in the rack, then the pipette too",
  put(O("test tube"), in_(O("rack"))), put(O("pipette"), in_(DEST)),
  scene=sc(ob("test-tube_1", 0.35, 0.25), ob("pipette_1", 0.35, -0.05), ob("rack_1", 0.65, 0.05)),
  out=["test-tube_1", "rack_1", "pipette_1", "rack_1"], note="'the pipette too' = in the same rack (0.02 fits)")

# ============================================================ woodshop
SRC = "woodshop"

sec(H, "plain", SRC)
I("pass me the mallet mate",
  pick(O("mallet")),
  scene=sc(ob("mallet_1", 0.45, 0.2), ob("hammer_1", 0.5, -0.15)),
  out=["mallet_1"], note="the only mallet; the hammer is another tool")
I("put the block plane away in the tool chest",
  put(O("block plane"), in_(O("tool chest"))),
  scene=sc(ob("block-plane_1", 0.35, 0.25), ob("tool-chest_1", 0.65, -0.15, rec=True)),
  out=["block-plane_1", "tool-chest_1"], note="'away' consumed; the plane (0.05) fits the chest (0.25)")
I("grab that tape measure for me",
  pick(O("tape measure")),
  scene=sc(ob("tape-measure_1", 0.45, 0.1), ob("pencil_1", 0.55, -0.2)),
  out=["tape-measure_1"], note="the only tape measure")

sec(H, "ordinal", SRC)
I("second chisel from the right, the wide one",
  pick(O("chisel"), af=[("rightmost", 2)], un=["wide"]),
  scene=sc(*row("chisel", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["defer"], note="width has no attribute key: 'wide' reported, defers")

sec(H, "superlative", SRC)
I("hand me the longest dowel",
  pick(O("dowel"), un=["longest"]),
  scene=sc(ob("dowel_1", 0.4, 0.2, size=(0.3, 0.02, 0.02)), ob("dowel_2", 0.55, -0.15, size=(0.45, 0.02, 0.02))),
  out=["defer"], note="length has no slot (README: 'longest' reported): defers")
I("hand me the smallest of the clamps",
  pick(O("clamp"), af=["smallest"]),
  scene=sc(ob("clamp_1", 0.4, 0.25, size=(0.15, 0.06, 0.04)), ob("clamp_2", 0.4, -0.1, size=(0.08, 0.03, 0.03)),
           ob("clamp_3", 0.65, 0.1, size=(0.25, 0.08, 0.05))),
  out=["clamp_2"], note="clamp_2 is clearly smallest ('of the clamps' adds no count)")

sec(H, "middle", SRC)
I("the middle clamp, yeah",
  pick(O("clamp"), af=["middle"]),
  scene=sc(*row("clamp", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["clamp_2"], note="three clamps in a row: clamp_2")

sec(H, "negation", SRC)
I("the chisel that isn't in the tool chest",
  pick(O("chisel"), in_(O("tool chest"), neg=True)),
  scene=sc(ob("tool-chest_1", 0.65, 0.1, rec=True), ob("chisel_1", 0.65, 0.1, z=0.1), ob("chisel_2", 0.35, -0.25)),
  out=["chisel_2"], note="chisel_1 lies inside the chest")

sec(H, "exclusion", SRC)
I("any screwdriver except the red one",
  pick(O("screwdriver", ex=[X("red")])),
  scene=sc(ob("screwdriver_1", 0.4, 0.2, "red"), ob("screwdriver_2", 0.55, -0.15, "yellow")),
  out=["screwdriver_2"], note="red excluded")

sec(H, "attribute", SRC)
I("the wooden mallet, not the rubber one",
  pick(O("mallet", m="wood", ex=[X(m="rubber")])),
  scene=sc(ob("mallet_1", 0.4, 0.2, material="rubber"), ob("mallet_2", 0.55, -0.15, material="wood")),
  out=["mallet_2"], note="wooden = wood")

sec(H, "coordination", SRC)
I("stick the hammer and the chisel in the tool chest",
  put(O("hammer"), in_(O("tool chest"))), put(O("chisel"), in_(O("tool chest"))),
  scene=sc(ob("hammer_1", 0.3, 0.25), ob("chisel_1", 0.25, -0.05), ob("tool-chest_1", 0.65, 0.0, rec=True)),
  out=["hammer_1", "tool-chest_1", "chisel_1", "tool-chest_1"], note="two puts into the one chest")

sec(H, "plural", SRC)
I("put the three clamps on the rack",
  put(O("clamp", n=3), on(O("rack"))),
  scene=sc(*row("clamp", 3, x=0.3, y0=0.3, dy=-0.2), ob("rack_1", 0.7, 0.0)),
  out=[["clamp_1", "clamp_2", "clamp_3"], "rack_1"] * 3, note="exactly three clamps, each onto the rack")

sec(H, "pronoun", SRC)
I("that saw you've got there, lay it on the rack",
  place(HELD, on(O("rack"))),
  scene=sc(ob("saw_1", 0.4, 0.2), ob("rack_1", 0.65, -0.15), held="saw_1"),
  out=["rack_1"], note="the held saw: only the place ('lay X on Y' = put)")

sec(H, "verb", SRC)
I("fetch me the block plane",
  pick(O("block plane")),
  scene=sc(ob("block-plane_1", 0.45, 0.2), ob("offcut_1", 0.55, -0.15)),
  out=["block-plane_1"], note="'fetch me' = pick")

sec(H, "verb-unsupported", SRC)
I("sand down that offcut",
  err=True,
  scene=sc(ob("offcut_1", 0.5, 0.0)), out=["defer"], note="sanding is unsupported: an error")
I("glue the dowel and then put it in the tool chest",
  err=True,
  scene=sc(ob("dowel_1", 0.4, 0.1), ob("tool-chest_1", 0.65, -0.15, rec=True)),
  out=["defer"], note="the put depends on the unsupported gluing step: the whole instruction is an error")

sec(H, "politeness", SRC)
I("when you've got a minute could you pass me the try square, cheers",
  pick(O("try square")),
  scene=sc(ob("try-square_1", 0.45, 0.2), ob("saw_1", 0.55, -0.2)),
  out=["try-square_1"], note="request frame and closer consumed")

sec(H, "typo", SRC)
I("the chisle next to the mallet",
  pick(O("chisel"), nxt(O("mallet"))),
  scene=sc(ob("chisel_1", 0.45, 0.3), ob("mallet_1", 0.45, 0.17), ob("chisel_2", 0.5, -0.3)),
  out=["chisel_1"], note="'chisle' = chisel; chisel_1 beside the mallet")

sec(H, "unparsed", SRC)
I("the screwdriver with the chewed-up handle",
  pick(O("screwdriver"), un=["chewed-up handle"]),
  scene=sc(ob("screwdriver_1", 0.45, 0.2), ob("screwdriver_2", 0.55, -0.15)),
  out=["defer"], note="a condition of a part: reported, defers")

sec(H, "correction", SRC)
I("the hammer - sorry, the mallet, the mallet",
  pick(O("mallet")),
  scene=sc(ob("hammer_1", 0.45, 0.2), ob("mallet_1", 0.55, -0.15)),
  out=["mallet_1"], note="hammer retracted; the repeat is one phrase")

sec(H, "relation", SRC)
I("the pencil to the left of the tape measure",
  pick(O("pencil"), left(O("tape measure"))),
  scene=sc(ob("tape-measure_1", 0.5, 0.0), ob("pencil_1", 0.5, 0.15), ob("pencil_2", 0.5, -0.2)),
  out=["pencil_1"], note="robot frame only: left = +y, pencil_1")

sec(H, "region", SRC)
I("put the mallet at the back of the bench",
  put(O("mallet"), on(T("back"))),
  scene=sc(table(), ob("mallet_1", 0.3, 0.1), ob("hammer_1", 0.3, -0.2)),
  out=["mallet_1", "table_1"], note="the bench is the work surface: its back region")

sec(H, "part", SRC)
I("the chisel in the bottom drawer of the tool chest",
  pick(O("chisel"), in_(O("drawer", part="bottom drawer", of=O("tool chest")))),
  scene=sc(ob("tool-chest_1", 0.75, 0.0),
           ob("drawer_1", 0.55, 0.0, cat="drawer", part_of="tool-chest_1", part="top drawer", z=0.2, rec=True),
           ob("drawer_2", 0.55, 0.0, cat="drawer", part_of="tool-chest_1", part="bottom drawer", z=0.05, rec=True),
           ob("chisel_1", 0.55, 0.0, z=0.2), ob("chisel_2", 0.55, 0.05, z=0.05)),
  out=["chisel_2"], note="chisel_2 lies in the bottom drawer, chisel_1 in the top one")

sec(H, "multiword", SRC)
I("grab the tape measure next to the try square",
  pick(O("tape measure"), nxt(O("try square"))),
  scene=sc(ob("tape-measure_1", 0.45, 0.3), ob("try-square_1", 0.45, 0.15), ob("tape-measure_2", 0.5, -0.25),
           ob("square_1", 0.65, -0.1, cat="square")),
  out=["tape-measure_1"], note="beside the try square")

sec(H, "comparative", SRC)
I("the offcut that's bigger than the mallet",
  pick(O("offcut"), A("larger_than", O("mallet"))),
  scene=sc(ob("offcut_1", 0.35, 0.25, size=(0.1, 0.05, 0.02)), ob("offcut_2", 0.35, -0.1, size=(0.4, 0.15, 0.05)),
           ob("mallet_1", 0.7, 0.1)),
  out=["offcut_2"], note="only offcut_2 is larger than the mallet")

sec(H, "cue-scope", SRC)
I("as you see it, the left chisel",
  pick(O("chisel"), af=["leftmost"], cue="robot"),
  scene=sc(*row("chisel", 2, x=0.5, y0=0.2, dy=-0.4), cam=True),
  out=["chisel_1"], note="'as you see it' = robot cue: left = +y")

sec(H, "frame-conflict", SRC)
I("the left pencil, from your view and mine",
  pick(O("pencil"), af=["leftmost"], conflict=["robot", "user"]),
  scene=sc(*row("pencil", 2, x=0.5, y0=0.2, dy=-0.4), user=True),
  out=["defer"], note="two viewers across the table name opposite sides: frame conflict, clarify")

sec(H, "ellipsis", SRC)
I("put the hammer in the tool chest, and the saw as well",
  put(O("hammer"), in_(O("tool chest"))), put(O("saw"), in_(DEST)),
  scene=sc(ob("hammer_1", 0.3, 0.25), ob("saw_1", 0.25, -0.25), ob("tool-chest_1", 0.7, 0.05, rec=True)),
  out=["hammer_1", "tool-chest_1", "saw_1", "tool-chest_1"], note="'as well' = the same chest; the saw's 0.12 fits")

sec(H, "other", SRC)
I("the chisel on the left goes in the tool chest, and the other chisel on the rack",
  put(O("chisel"), in_(O("tool chest")), af=["leftmost"]), put(O("chisel", other=True), on(O("rack"))),
  scene=sc(*row("chisel", 2, x=0.3, y0=0.25, dy=-0.4), ob("tool-chest_1", 0.7, 0.25, rec=True),
           ob("rack_1", 0.7, -0.25)),
  out=["chisel_1", "tool-chest_1", "chisel_2", "rack_1"], note="leftmost chisel_1 in the chest, the other onto the rack")
