"""Heldout4 split (session 5's first fresh split; scored once untouched at e8894d0, tuned on
since), part A (author F4): ordinals, superlatives, middle / centre, comparatives, spatial
relations, table regions, the cue's scope and contradictory cues.

Voices new to the corpus: hotel-housekeeping, mechanic (garage / workbench), pharmacy
(pills, bottles, trays), classroom (a teacher to a classroom robot), cafe-barista,
stage-crew (props, cues). Every expected program is written by hand from the schema's
meaning (language/query.py, interfaces.md section 3) and data/corpus/README.md's
conventions, never from a parser run; the author ran no parser, grounder or bench on these
items. Scene frames as in kit.py: robot left = +y, front = nearer the robot (small x); the
standard camera, and the user when posed, stand across the table (their left = -y, their
front = large x). Without a cue a directional word is read in every viewer frame the scene
offers; frames that disagree make the label "defer".

The conventions parts A-C applied beyond the README of the time (and those of parts D-F)
moved into data/corpus/README.md ("Added in session 5 (heldout4 ...)") after the split's
first run.
"""

from build import I, sec
from kit import *

H = "heldout4"


def table(**kw):
    """The work surface as an object (so a table-region outcome has an id): top at z = 0."""
    return o("table_1", 0.5, 0.0, z=-0.01, graspable=False, **kw)


# --------------------------------------------------------------- ordinals
sec(H, "ordinal", "hotel-housekeeping")
I("Can you grab me the second pillow from the left?", pick(O("pillow"), af=[("leftmost", 2)]),
  scene=S(*row("pillow", 4, size=(0.15, 0.1, 0.06)), cam=False), out=["pillow_2"],
  note="robot frame only: from +y pillow_1, pillow_2")
I("take the third toilet roll from your right",
  pick(O("toilet roll"), af=[("rightmost", 3)], cue="robot"),
  scene=S(*row("toilet roll", 5, dy=-0.1, size=(0.1, 0.1, 0.1))), out=["toilet-roll_3"],
  note="'your right' = robot frame; from -y: 5, 4, 3")

sec(H, "ordinal", "mechanic")
I("Pass me the third socket from your right.", pick(O("socket"), af=[("rightmost", 3)], cue="robot"),
  scene=S(*row("socket", 5, dy=-0.1, size=(0.03, 0.03, 0.04))), out=["socket_3"],
  note="robot frame (cue): from -y socket_5, socket_4, socket_3")
I("grab the second wrench from the end", pick(O("wrench"), af=[("last", 2)]),
  scene=S(*row("wrench", 5, dy=-0.1, size=(0.2, 0.04, 0.02)), cam=False), out=["defer"],
  note="'second from the end', end not named = last rank 2: wrench_2 from one end, wrench_4 from the other")

sec(H, "ordinal", "pharmacy")
I("Take the fourth pill bottle from the left", pick(O("pill bottle"), af=[("leftmost", 4)]),
  scene=S(*row("pill bottle", 6, dy=-0.1, size=(0.05, 0.05, 0.09))), out=["defer"],
  note="no cue, camera across: robot's fourth from the left is pill-bottle_4, the camera's pill-bottle_3")
I("Take the second blister pack from my right.", pick(O("blister pack"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("blister pack", 4, size=(0.1, 0.07, 0.01)), user=True), out=["blister-pack_2"],
  note="user across the table: the user's right is +y: blister-pack_1, blister-pack_2")

sec(H, "ordinal", "classroom")
I("Robot, bring me the first crayon box on the left.", pick(O("crayon box"), af=["leftmost"]),
  scene=S(*row("crayon box", 3, size=(0.12, 0.08, 0.03)), cam=False), out=["crayon-box_1"],
  note="'the first X on the left' = leftmost; robot frame only")
I("Pick up the last marker, please.", pick(O("marker"), af=["last"]),
  scene=S(*row("marker", 3), cam=False), out=["defer"],
  note="'last' without a named end: marker_1 from one end, marker_3 from the other")

sec(H, "ordinal", "cafe-barista")
I("grab the second cup from the front", pick(O("cup"), af=[("frontmost", 2)]),
  scene=S(*col("cup", 3)), out=["cup_2"],
  note="of three in a column the second from either front is cup_2: robot and camera agree")
I("can I get the third pitcher from your left", pick(O("pitcher"), af=[("leftmost", 3)], cue="robot"),
  scene=S(*row("pitcher", 4, size=(0.1, 0.1, 0.15))), out=["pitcher_3"],
  note="robot frame (cue): from +y 1, 2, 3")

sec(H, "ordinal", "stage-crew")
I("Stand by props. Take the second lantern from the right.", pick(O("lantern"), af=[("rightmost", 2)]),
  scene=S(*row("lantern", 3, size=(0.1, 0.1, 0.2)), cam=False), out=["lantern_2"],
  note="'stand by props' is a stage call (procedure words); of three the second from the right is the middle")

sec(H, "ordinal", "stage-crew")
I("Can I get the skull from the shelf, the second one from the right?",
  pick(O("skull"), on(O("shelf")), af=[("rightmost", 2)]),
  scene=S(o("shelf_1", 0.65, 0.0, size=(0.25, 0.6, 0.2), graspable=False, receptacle=True),
          o("skull_1", 0.65, 0.2, "white", size=(0.12, 0.12, 0.15), z=0.275),
          o("skull_2", 0.65, 0.0, "white", size=(0.12, 0.12, 0.15), z=0.275),
          o("skull_3", 0.65, -0.2, "white", size=(0.12, 0.12, 0.15), z=0.275),
          o("skull_4", 0.35, -0.4, "white", size=(0.12, 0.12, 0.15)), cam=False),
  out=["skull_2"], note="the rank counts the skulls on the shelf only (1-3): from the right 3, 2; counting skull_4 on "
                        "the table would give skull_3; robot only")

# --------------------------------------------------------------- superlatives
sec(H, "superlative", "hotel-housekeeping")
I("grab the towel closest to the sink", pick(O("towel"), closest(O("sink"))),
  scene=S(o("sink_1", 0.6, 0.35, size=(0.3, 0.3, 0.1), graspable=False),
          o("towel_1", 0.55, 0.05, "white", size=(0.2, 0.1, 0.04)),
          o("towel_2", 0.4, -0.2, "white", size=(0.2, 0.1, 0.04)),
          o("towel_3", 0.75, -0.35, "white", size=(0.2, 0.1, 0.04))), out=["towel_1"],
  note="towel_1 is 0.30 m from the sink centre, the others 0.59 m and 0.70 m")
I("Could you get the second closest water bottle to the ice bucket?",
  pick(O("water bottle"), closest(O("ice bucket"), rank=2)),
  scene=S(o("ice-bucket_1", 0.5, 0.0, "silver", size=(0.15, 0.15, 0.2)),
          o("water-bottle_1", 0.5, 0.15, size=(0.07, 0.07, 0.22)),
          o("water-bottle_2", 0.5, -0.3, size=(0.07, 0.07, 0.22)),
          o("water-bottle_3", 0.75, 0.35, size=(0.07, 0.07, 0.22))), out=["water-bottle_2"],
  note="distances to the bucket: 1: 0.15, 2: 0.30, 3: 0.43; the second closest is 2")

I("Grab whichever towel's furthest from the lamp.", pick(O("towel"), farthest(O("lamp"))),
  scene=S(o("lamp_1", 0.7, 0.35, size=(0.15, 0.15, 0.35), graspable=False),
          o("towel_1", 0.5, 0.1, "white", size=(0.2, 0.1, 0.04)), o("towel_2", 0.4, -0.3, "white", size=(0.2, 0.1, 0.04)),
          o("towel_3", 0.6, -0.05, "white", size=(0.2, 0.1, 0.04))), out=["towel_2"],
  note="'furthest' = farthest; towel_2 is 0.72 m from the lamp, towel_3 0.41 m, towel_1 0.32 m")

sec(H, "superlative", "mechanic")
I("Hand me the bolt nearest the drain pan.", pick(O("bolt"), closest(O("drain pan"))),
  scene=S(o("drain-pan_1", 0.45, -0.25, "black", size=(0.3, 0.3, 0.05), graspable=False),
          o("bolt_1", 0.5, 0.2, size=(0.02, 0.02, 0.05)), o("bolt_2", 0.55, 0.0, size=(0.02, 0.02, 0.05)),
          o("bolt_3", 0.7, 0.3, size=(0.02, 0.02, 0.05))), out=["bolt_2"],
  note="'nearest the drain pan' = closest_to; bolt_2 is 0.27 m away, bolt_1 0.45 m, bolt_3 0.61 m")
I("gimme the biggest socket", pick(O("socket"), af=["largest"]),
  scene=S(o("socket_1", 0.5, 0.2, size=(0.03, 0.03, 0.04)), o("socket_2", 0.5, 0.05, size=(0.05, 0.05, 0.06)),
          o("socket_3", 0.5, -0.1, size=(0.035, 0.035, 0.045))), out=["socket_2"],
  note="socket_2 has about three times the volume of the next one")

sec(H, "superlative", "pharmacy")
I("Get me the bottle farthest from the register.", pick(O("bottle"), farthest(O("register"))),
  scene=S(o("register_1", 0.4, 0.35, size=(0.3, 0.25, 0.12), graspable=False),
          *row("bottle", 3, x=0.55, y0=0.1, dy=-0.2)), out=["bottle_3"],
  note="bottle_3 (y -0.3) is farthest from the register at y 0.35")

sec(H, "superlative", "classroom")
I("Robot, pass me the ruler closest to you.", pick(O("ruler"), af=["frontmost"], cue="robot"),
  scene=S(*col("ruler", 3, dx=0.15, size=(0.03, 0.3, 0.005))), out=["ruler_1"],
  note="'closest to you' = frontmost + cue robot: the smallest x")
I("Can you get the green marker closest to the globe?", pick(O("marker", "green"), closest(O("globe"))),
  scene=S(o("globe_1", 0.55, 0.0, "blue", size=(0.2, 0.2, 0.3), graspable=False),
          o("marker_1", 0.55, 0.14, "red"), o("marker_2", 0.55, -0.22, "green"),
          o("marker_3", 0.3, 0.3, "green")), out=["marker_2"],
  note="the red marker is nearest the globe; among the green ones marker_2 (0.22 m) beats marker_3 (0.39 m)")

sec(H, "superlative", "cafe-barista")
I("Grab the pitcher closest to me", pick(O("pitcher"), af=["frontmost"], cue="user"),
  scene=S(*col("pitcher", 3, size=(0.1, 0.1, 0.15)), user=True), out=["pitcher_3"],
  note="'closest to me' = frontmost in the user frame; the user stands across: the largest x")

sec(H, "superlative", "stage-crew")
I("Take the sword that's farthest from the crown", pick(O("sword"), farthest(O("crown"))),
  scene=S(o("crown_1", 0.5, 0.3, "gold", size=(0.15, 0.15, 0.1)),
          o("sword_1", 0.45, 0.05, size=(0.5, 0.06, 0.03)), o("sword_2", 0.6, -0.35, size=(0.5, 0.06, 0.03))),
  out=["sword_2"], note="sword_2 is 0.66 m from the crown, sword_1 0.25 m")

# --------------------------------------------------------------- middle / centre
sec(H, "middle", "hotel-housekeeping")
I("hand me the middle pillow", pick(O("pillow"), af=["middle"]),
  scene=S(*row("pillow", 3, size=(0.15, 0.1, 0.06))), out=["pillow_2"],
  note="three in a row along y: the middle is the same in every frame")

sec(H, "middle", "cafe-barista")
I("Grab the cup in the middle.", pick(O("cup"), af=["middle"]),
  scene=S(*row("cup", 5, dy=-0.12)), out=["cup_3"], note="five in a row: the third is the middle in any frame")

sec(H, "middle", "mechanic")
I("get me the middle screwdriver", pick(O("screwdriver"), af=["middle"]),
  scene=S(*row("screwdriver", 4, dy=-0.12, size=(0.2, 0.03, 0.03))), out=["defer"],
  note="four in a row have no middle one")

sec(H, "middle", "stage-crew")
I("Props, take the goblet in the middle of the three.", pick(O("goblet"), af=["middle"]),
  scene=S(*row("goblet", 3, size=(0.08, 0.08, 0.15))), out=["goblet_2"],
  note="'of the three' is no count; the middle of three in a row is goblet_2")

sec(H, "middle", "classroom")
I("Robot, bring me the middle globe.", pick(O("globe"), af=["middle"]),
  scene=S(o("globe_1", 0.3, 0.0, size=(0.15, 0.15, 0.2)), o("globe_2", 0.5, 0.25, size=(0.15, 0.15, 0.2)),
          o("globe_3", 0.65, -0.2, size=(0.15, 0.15, 0.2)), cam=False), out=["defer"],
  note="spread 0.35 m along x (middle globe_2) and 0.45 m along y (middle globe_1): the axis is latent")

sec(H, "middle", "pharmacy")
I("Take the counting tray in the centre.", pick(O("counting tray"), af=["center"]),
  scene=S(o("counting-tray_1", 0.5, 0.0), o("counting-tray_2", 0.3, 0.0), o("counting-tray_3", 0.7, 0.0),
          o("counting-tray_4", 0.5, 0.3), o("counting-tray_5", 0.5, -0.3)), out=["counting-tray_1"],
  note="'in the centre' (no table named) = anchor-free center; a plus of five trays, tray 1 at its centre")

# --------------------------------------------------------------- comparatives
sec(H, "comparative", "cafe-barista")
I("Hand me the bigger of the two milk jugs", pick(O("milk jug"), af=["largest"]),
  scene=S(o("milk-jug_1", 0.5, 0.15, size=(0.08, 0.08, 0.1)), o("milk-jug_2", 0.5, -0.15, size=(0.11, 0.11, 0.16))),
  out=["milk-jug_2"], note="'of the two' is no count; jug 2 has about 3 times the volume")
I("pass me the taller mug", pick(O("mug"), af=["tallest"]),
  scene=S(o("mug_1", 0.5, 0.15, size=(0.09, 0.09, 0.100)), o("mug_2", 0.5, -0.15, size=(0.09, 0.09, 0.102))),
  out=["defer"], note="near tie: 2 mm of height between the two mugs")

sec(H, "comparative", "mechanic")
I("Hand me the taller oil can.", pick(O("oil can"), af=["tallest"]),
  scene=S(o("oil-can_1", 0.5, 0.15, size=(0.08, 0.08, 0.15)), o("oil-can_2", 0.5, -0.15, size=(0.08, 0.08, 0.25))),
  out=["oil-can_2"], note="0.25 m against 0.15 m")

sec(H, "comparative", "pharmacy")
I("Grab whichever bottle is bigger than that box.", pick(O("bottle"), A("larger_than", O("box"))),
  scene=S(o("box_1", 0.5, 0.3, size=(0.1, 0.06, 0.08)), o("bottle_1", 0.5, 0.05, size=(0.09, 0.09, 0.2)),
          o("bottle_2", 0.5, -0.2, size=(0.04, 0.04, 0.08))), out=["bottle_1"],
  note="volumes: box 0.48 l, bottle_1 1.6 l, bottle_2 0.13 l")

sec(H, "comparative", "classroom")
I("Pass me the smaller of the two pencil cases.", pick(O("pencil case"), af=["smallest"]),
  scene=S(o("pencil-case_1", 0.5, 0.2, size=(0.22, 0.08, 0.06)), o("pencil-case_2", 0.5, -0.1, size=(0.15, 0.05, 0.04))),
  out=["pencil-case_2"], note="0.3 l against 1.06 l")

sec(H, "comparative", "stage-crew")
I("take the bigger crown", pick(O("crown"), af=["largest"]),
  scene=S(o("crown_1", 0.5, 0.2, "gold", size=(0.18, 0.18, 0.12)), o("crown_2", 0.5, -0.1, "gold", size=(0.12, 0.12, 0.08))),
  out=["crown_1"], note="'the bigger X' without 'than' = largest; crown_1 has over three times the volume")

# --------------------------------------------------------------- relations
sec(H, "relation", "hotel-housekeeping")
I("Grab the soap next to the shampoo.", pick(O("soap"), nxt(O("shampoo"))),
  scene=S(o("shampoo_1", 0.5, 0.1, size=(0.06, 0.06, 0.18)), o("soap_1", 0.5, 0.02, size=(0.08, 0.05, 0.03)),
          o("soap_2", 0.5, -0.3, size=(0.08, 0.05, 0.03))), out=["soap_1"],
  note="soap_1 is 2 cm from the shampoo bottle, soap_2 0.36 m")
I("take the cup that's on the tray", pick(O("cup"), on(O("tray"))),
  scene=S(o("tray_1", 0.5, 0.15), o("cup_1", 0.5, 0.15, "white", z=0.03 + 0.05), o("cup_2", 0.45, -0.25, "white")),
  out=["cup_1"], note="cup_1 stands on the tray (bottom at its top), cup_2 on the table")

sec(H, "relation", "mechanic")
I("Hand me the wrench left of the vise.", pick(O("wrench"), left(O("vise"))),
  scene=S(o("vise_1", 0.5, 0.0, size=(0.15, 0.12, 0.12), graspable=False),
          o("wrench_1", 0.5, 0.2, size=(0.2, 0.04, 0.02)), o("wrench_2", 0.5, -0.2, size=(0.2, 0.04, 0.02))),
  out=["defer"], note="no cue, camera across: robot's left of the vise is wrench_1, the camera's wrench_2")
I("Get the socket behind the ratchet, from where you are.", pick(O("socket"), behind(O("ratchet")), cue="robot"),
  scene=S(o("ratchet_1", 0.5, 0.0, size=(0.22, 0.04, 0.03)), o("socket_1", 0.65, 0.0, size=(0.03, 0.03, 0.04)),
          o("socket_2", 0.35, 0.0, size=(0.03, 0.03, 0.04))), out=["socket_1"],
  note="'from where you are' = robot cue: behind = farther from the robot (x 0.65)")

I("Yo, toss me that rag by the jack.", pick(O("rag"), near(O("jack"))),
  scene=S(o("jack_1", 0.6, 0.2, "red", size=(0.3, 0.15, 0.12), graspable=False),
          o("rag_1", 0.6, 0.06, "blue", size=(0.15, 0.12, 0.02)), o("rag_2", 0.35, -0.3, "blue", size=(0.15, 0.12, 0.02))),
  out=["rag_1"], note="'toss me' = hand me (pick); 'by the Y' = near; rag_1 lies half a centimetre from the jack")

sec(H, "relation", "pharmacy")
I("Pick up the pill bottle between the scale and the register.",
  pick(O("pill bottle"), *between(O("scale"), O("register"))),
  scene=S(o("scale_1", 0.5, 0.3, size=(0.15, 0.15, 0.05), graspable=False),
          o("register_1", 0.5, -0.3, size=(0.3, 0.25, 0.12), graspable=False),
          o("pill-bottle_1", 0.5, 0.0, size=(0.05, 0.05, 0.09)), o("pill-bottle_2", 0.3, 0.45, size=(0.05, 0.05, 0.09))),
  out=["pill-bottle_1"], note="pill-bottle_1 sits on the segment between the two; pill-bottle_2 beyond the scale")

sec(H, "relation", "classroom")
I("Robot, grab the glue stick in front of the pencil case.", pick(O("glue stick"), front(O("pencil case"))),
  scene=S(o("pencil-case_1", 0.5, 0.0, size=(0.22, 0.08, 0.06)), o("glue-stick_1", 0.35, 0.0, size=(0.03, 0.03, 0.1)),
          o("glue-stick_2", 0.5, -0.35, size=(0.03, 0.03, 0.1))), out=["glue-stick_1"],
  note="robot frame: glue-stick_1 is in front (nearer the robot); from the camera nothing is in front of the "
       "case (glue-stick_2 is beside it, 90 degrees off the axis), so the only reading with a referent is glue-stick_1")

I("Robot, can you hand me the eraser that's next to the globe, please?", pick(O("eraser"), nxt(O("globe"))),
  scene=S(o("globe_1", 0.55, 0.2, size=(0.2, 0.2, 0.3), graspable=False),
          o("eraser_1", 0.55, 0.06, size=(0.12, 0.05, 0.03)), o("eraser_2", 0.4, -0.3, size=(0.12, 0.05, 0.03))),
  out=["eraser_1"], note="eraser_1 is 1.5 cm from the globe's box, eraser_2 over 0.4 m away")

sec(H, "relation", "cafe-barista")
I("Take the cup near the espresso machine", pick(O("cup"), near(O("espresso machine"))),
  scene=S(o("espresso-machine_1", 0.6, 0.25, size=(0.3, 0.3, 0.4), graspable=False),
          o("cup_1", 0.6, 0.06, size=(0.08, 0.08, 0.1)), o("cup_2", 0.4, -0.3, size=(0.08, 0.08, 0.1))),
  out=["cup_1"], note="cup_1 touches the machine's side, cup_2 is over 0.4 m away")
I("Grab the spoon in the cup next to the register.",
  pick(O("spoon"), in_(O("cup")), nxt(O("register"), 0)),
  scene=S(o("register_1", 0.5, 0.35, size=(0.3, 0.25, 0.12), graspable=False),
          o("cup_1", 0.5, 0.18, size=(0.08, 0.08, 0.1)), o("spoon_1", 0.5, 0.18, size=(0.03, 0.03, 0.15), z=0.09),
          o("cup_2", 0.5, -0.25, size=(0.08, 0.08, 0.1)), o("spoon_2", 0.5, -0.25, size=(0.03, 0.03, 0.15), z=0.09)),
  out=["spoon_1"], note="each cup holds a spoon; cup_1 is 1 cm from the register, cup_2 0.44 m")

sec(H, "relation", "stage-crew")
I("Take the dagger on the stool.", pick(O("dagger"), on(O("stool"))),
  scene=S(o("stool_1", 0.55, 0.2, size=(0.25, 0.25, 0.3), graspable=False, receptacle=True),
          o("dagger_1", 0.55, 0.2, size=(0.25, 0.04, 0.02), z=0.31), o("dagger_2", 0.45, -0.2, size=(0.25, 0.04, 0.02))),
  out=["dagger_1"], note="dagger_1 lies on the stool's top (0.30 m), dagger_2 on the table")

# --------------------------------------------------------------- table regions
sec(H, "region", "hotel-housekeeping")
I("Put the tissue box on the left side of the table.", put(O("tissue box"), on(T("left"))),
  scene=S(table(), o("tissue-box_1", 0.4, 0.0, size=(0.2, 0.12, 0.1))), out=["tissue-box_1", "defer"],
  note="one tissue box; the left half is +y for the robot and -y for the camera: the goal differs by frame")

sec(H, "region", "cafe-barista")
I("set the pitcher down in the middle of the table", put(O("pitcher"), on(T("center"))),
  scene=S(table(), o("pitcher_1", 0.3, 0.3, size=(0.1, 0.1, 0.15)), o("cup_1", 0.3, -0.3)),
  out=["pitcher_1", "table_1"], note="the table centre is frame-free; 'set X down in' = put")

sec(H, "region", "mechanic")
I("grab the rag off the back of the workbench", pick(O("rag"), on(T("back"))),
  scene=S(table(), o("rag_1", 0.85, 0.1, "red", size=(0.2, 0.2, 0.02)), o("rag_2", 0.2, -0.1, "red", size=(0.2, 0.2, 0.02)),
          cam=False), out=["rag_1"], note="the workbench is the table; robot frame only: back = large x")

sec(H, "region", "pharmacy")
I("Move the basket to the front right corner of the table, from your side.",
  put(O("basket"), on(T("front_right")), cue="robot"),
  scene=S(table(), o("basket_1", 0.6, 0.2)), out=["basket_1", "table_1"],
  note="'from your side' = robot cue: one goal corner (small x, -y)")

sec(H, "region", "classroom")
I("Take the globe off the right side of the table.", pick(O("globe"), on(T("right"))),
  scene=S(table(), o("globe_1", 0.5, 0.3, size=(0.15, 0.15, 0.2)), o("globe_2", 0.5, -0.3, size=(0.15, 0.15, 0.2)),
          cam=False), out=["globe_2"], note="robot frame only: the right half is -y")

sec(H, "region", "cafe-barista")
I("Slide the tray to the back of the counter.", put(O("tray"), on(T("back"))),
  scene=S(table(), o("tray_1", 0.3, 0.0), o("cup_1", 0.3, 0.35), cam=False), out=["tray_1", "table_1"],
  note="the counter is the work surface (the table); robot only: back = large x")

sec(H, "region", "hotel-housekeeping")
I("Grab the cup from the front left corner of the table, from where I'm standing.",
  pick(O("cup"), on(T("front_left")), cue="user"),
  scene=S(table(), o("cup_1", 0.8, -0.3), o("cup_2", 0.2, 0.3), o("cup_3", 0.8, 0.3), user=True), out=["cup_1"],
  note="user across the table: their front is large x, their left -y: cup_1; the robot's front left would be cup_2")

sec(H, "region", "stage-crew")
I("Put the lantern at the back of the table, from the camera's view.", put(O("lantern"), on(T("back")), cue="camera"),
  scene=S(table(), o("lantern_1", 0.6, 0.2, size=(0.1, 0.1, 0.2))), out=["lantern_1", "table_1"],
  note="one lantern; the camera's back half is small x; 'at the back of the table' as a destination = on region back")

# --------------------------------------------------------------- cue scope
sec(H, "cue-scope", "pharmacy")
I("From my side: grab the left bottle and put it in the right basket.",
  pick(O("bottle"), af=["leftmost"], cue="user"), place(HELD, in_(O("basket")), af=["rightmost"], cue="user"),
  scene=S(o("bottle_1", 0.45, 0.2), o("bottle_2", 0.45, -0.2), o("basket_1", 0.7, 0.35, receptacle=True),
          o("basket_2", 0.7, -0.35, receptacle=True), user=True),
  out=["bottle_2", "basket_1"], note="the user stands across: their left is -y (bottle_2), their right +y (basket_1); "
                                     "the opening cue covers both primitives")

sec(H, "cue-scope", "classroom")
I("From the camera's point of view, pick the crayon on the left and drop it in the cup on the right.",
  pick(O("crayon"), af=["leftmost"], cue="camera"), place(HELD, in_(O("cup")), af=["rightmost"], cue="camera"),
  scene=S(o("crayon_1", 0.4, 0.2, "red", size=(0.09, 0.01, 0.01)), o("crayon_2", 0.4, -0.2, "red", size=(0.09, 0.01, 0.01)),
          o("cup_1", 0.65, 0.25, receptacle=True), o("cup_2", 0.65, -0.25, receptacle=True)),
  out=["crayon_2", "cup_1"], note="camera across: its left is -y, its right +y, for both primitives")

sec(H, "cue-scope", "hotel-housekeeping")
I("Put the left pillow on the bed, your left.",
  pick(O("pillow"), af=["leftmost"], cue="robot"), place(HELD, on(O("bed")), cue="robot"),
  scene=S(o("pillow_1", 0.35, 0.2, size=(0.15, 0.1, 0.06)), o("pillow_2", 0.35, -0.2, size=(0.15, 0.1, 0.06)),
          o("bed_1", 0.75, 0.0, size=(0.4, 0.5, 0.1), graspable=False, receptacle=True)),
  out=["pillow_1", "bed_1"], note="the cue at the end is sentence-level: robot frame, left = +y")

sec(H, "cue-scope", "mechanic")
I("From where you're standing, put the torque wrench left of the vise and the socket wrench right of it.",
  put(O("torque wrench"), left(O("vise")), cue="robot"), put(O("socket wrench"), right(DEST), cue="robot"),
  scene=S(o("vise_1", 0.55, 0.0, size=(0.15, 0.12, 0.12), graspable=False),
          o("torque-wrench_1", 0.3, 0.3, size=(0.3, 0.04, 0.03)), o("socket-wrench_1", 0.3, -0.3, size=(0.25, 0.04, 0.03))),
  out=["torque-wrench_1", "vise_1", "socket-wrench_1", "vise_1"],
  note="'right of it' = right of the previous destination (the vise); robot cue on all four steps")

# --------------------------------------------------------------- contradictory cues
sec(H, "frame-conflict", "cafe-barista")
I("Grab the cup on my left, the robot's left.", pick(O("cup"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("cup", 2, y0=0.2, dy=-0.4), user=True), out=["defer"],
  note="the user's left is cup_2 (-y), the robot's cup_1: the named frames disagree")

sec(H, "frame-conflict", "mechanic")
I("Grab the socket on your left, from my side.", pick(O("socket"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(*row("socket", 2, y0=0.15, dy=-0.3, size=(0.03, 0.03, 0.04)), user=True), out=["defer"],
  note="'your left' (robot: socket_1) against 'from my side' (user: socket_2)")

sec(H, "frame-conflict", "stage-crew")
I("Second candle from my left as you see it.", pick(O("candle"), af=[("leftmost", 2)], conflict=("user", "robot")),
  scene=S(*row("candle", 4, size=(0.04, 0.04, 0.2)), user=True), out=["defer"],
  note="'my left' (user) against 'as you see it' (robot): candle_3 against candle_2")

sec(H, "frame-conflict", "pharmacy")
I("The bottle on your right, from my point of view.", pick(O("bottle"), af=["rightmost"], conflict=("robot", "user")),
  scene=S(*row("bottle", 3), user=True), out=["defer"],
  note="'your right' (robot: bottle_3) and 'from my point of view' (user: bottle_1)")
