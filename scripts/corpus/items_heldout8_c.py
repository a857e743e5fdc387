"""heldout8, part C (author F12, ids 001-099 of each class, after parts A and B): voices
``toy-repair`` (a toy repairer at a workbench: teddy bears, rag dolls, tin soldiers, wind-up
robots, music boxes, glue pots, tweezers, springs) and ``laundry`` (sorting and putting away
washing on a folding table: socks, pegs, hangers, towels, detergent bottles and pods, a
laundry bag, a hamper). Same rules and conventions as part A (its docstring).
"""

from build import I, sec
from kit import *

H = "heldout8"
SZ = {
    "teddy bear": (0.15, 0.12, 0.2), "music box": (0.12, 0.09, 0.07), "tin soldier": (0.02, 0.02, 0.06),
    "tweezers": (0.12, 0.02, 0.01), "screwdriver": (0.15, 0.02, 0.02), "wind-up robot": (0.06, 0.05, 0.1),
    "toy robot": (0.06, 0.05, 0.1), "rag doll": (0.25, 0.12, 0.05), "toy car": (0.1, 0.05, 0.04),
    "box": (0.3, 0.2, 0.15), "shelf": (0.4, 0.2, 0.03), "towel": (0.3, 0.2, 0.04), "glue pot": (0.06, 0.06, 0.07),
    "spring": (0.03, 0.03, 0.04), "tin": (0.12, 0.12, 0.06), "drawer": (0.28, 0.3, 0.1), "train": (0.15, 0.05, 0.06),
    "sock": (0.2, 0.08, 0.02), "detergent pod": (0.04, 0.04, 0.03), "detergent bottle": (0.12, 0.08, 0.25),
    "fabric softener": (0.1, 0.07, 0.25), "hamper": (0.4, 0.35, 0.45), "peg": (0.07, 0.01, 0.015),
    "hanger": (0.4, 0.2, 0.02), "shirt": (0.3, 0.25, 0.03), "laundry bag": (0.35, 0.3, 0.1),
    "dryer sheet box": (0.12, 0.08, 0.1), "lint roller": (0.2, 0.06, 0.06), "stain remover": (0.06, 0.06, 0.2),
    "pillowcase": (0.3, 0.2, 0.02), "basket": (0.4, 0.3, 0.2), "compartment": (0.2, 0.35, 0.45),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object sized from SZ (else kit's sizes), standing on the table; its label is the
    SZ name the id spells (so "wind-up-robot_1" is a "wind-up robot"), else the id's words."""
    stem = oid.rsplit("_", 1)[0]
    cat = kw.pop("cat", None) or {k.replace(" ", "-"): k for k in SZ}.get(stem) or stem.replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, cat=cat, **kw)


def table() -> dict:
    return o("table_1", 0.5, 0.0, cat="table", z=-0.01)


# ================================================================ toy-repair

sec(H, "plain", "toy-repair")
I("Hand me the music box.", pick(O("music box")),
  scene=S(b("music-box_1", 0.5, 0.0), b("teddy-bear_1", 0.45, 0.3), b("teddy-bear_2", 0.45, -0.3)),
  out=["music-box_1"], note="one music box between two teddy bears")
I("the tin soldier", pick(O("tin soldier")),
  scene=S(b("tin-soldier_1", 0.45, 0.15), b("tin-soldier_2", 0.45, -0.15), b("spring_1", 0.6, 0.0)),
  out=["defer"], note="two identical tin soldiers, nothing to tell them apart")
I("I need the tweezers now.", pick(O("tweezers")),
  scene=S(b("tweezers_1", 0.45, 0.0), b("screwdriver_1", 0.45, 0.25), b("screwdriver_2", 0.45, -0.25)),
  out=["tweezers_1"], note="README: tweezers is one object (no count); one pair on the bench")

sec(H, "ordinal", "toy-repair")
I("the fourth tin soldier from the left", pick(O("tin soldier"), af=[("leftmost", 4)]),
  scene=S(*row("tin soldier", 5, y0=0.3, dy=-0.15, size=SZ["tin soldier"]), cam=False),
  out=["tin-soldier_4"], note="robot frame only: from the left (+y) _1 .. _4")

sec(H, "superlative", "toy-repair")
I("Pass me the smallest screwdriver, would you.", pick(O("screwdriver"), af=["smallest"]),
  scene=S(b("screwdriver_1", 0.45, 0.2, size=(0.2, 0.03, 0.03)), b("screwdriver_2", 0.45, 0.0, size=(0.1, 0.015, 0.015)),
          b("screwdriver_3", 0.45, -0.2, size=(0.15, 0.02, 0.02))),
  out=["screwdriver_2"], note="screwdriver_2 is the smallest by volume")

sec(H, "middle", "toy-repair")
I("the middle teddy bear", pick(O("teddy bear"), af=["middle"]),
  scene=S(*row("teddy bear", 3, y0=0.25, dy=-0.25, size=SZ["teddy bear"]), cam=False),
  out=["teddy-bear_2"], note="three bears in a row; teddy-bear_2 in the middle")

sec(H, "negation", "toy-repair")
I("the toy car that isn't in the box", pick(O("toy car"), in_(O("box"), neg=True)),
  scene=S(b("box_1", 0.65, 0.2), b("toy-car_1", 0.65, 0.2, z=0.03), b("toy-car_2", 0.4, -0.2)),
  out=["toy-car_2"], note="toy-car_1 sits inside the box; toy-car_2 on the bench")

sec(H, "other", "toy-repair")
I("Put the red toy car in the box and the other toy car on the shelf.",
  put(O("toy car", "red"), in_(O("box"))), put(O("toy car", other=True), on(O("shelf"))),
  scene=S(b("toy-car_1", 0.35, 0.25, "red"), b("toy-car_2", 0.35, 0.0, "blue"), b("box_1", 0.7, 0.25),
          b("shelf_1", 0.7, -0.2)),
  out=["toy-car_1", "box_1", "toy-car_2", "shelf_1"], note="the other toy car = the blue one")

sec(H, "correction", "toy-repair")
I("Put the spring in the tin -- actually, make it the drawer.", put(O("spring"), in_(O("drawer"))),
  scene=S(b("spring_1", 0.35, 0.0), b("tin_1", 0.7, 0.25), b("drawer_1", 0.7, -0.2)),
  out=["spring_1", "drawer_1"], note="README: 'actually, make it' corrects the destination")

sec(H, "multiword", "toy-repair")
I("Grab the wind-up robot.", pick(O("wind-up robot")),
  scene=S(b("wind-up-robot_1", 0.45, 0.2), b("toy-robot_1", 0.45, -0.1), b("toy-robot_2", 0.6, -0.3)),
  out=["wind-up-robot_1"], note="a plain toy robot is no wind-up robot")
I("pass me the rag doll", pick(O("rag doll")),
  scene=S(b("rag-doll_1", 0.45, 0.2), b("teddy-bear_1", 0.45, -0.15), b("teddy-bear_2", 0.65, -0.3)),
  out=["rag-doll_1"], note="one rag doll")

sec(H, "verb", "toy-repair")
I("Lay the teddy bear on the towel.", put(O("teddy bear"), on(O("towel"))),
  scene=S(b("teddy-bear_1", 0.35, 0.2), b("towel_1", 0.7, -0.1, receptacle=True), b("music-box_1", 0.35, -0.2)),
  out=["teddy-bear_1", "towel_1"], note="lay X on Y = put on; the towel receives it")
I("Plonk the wind-up robot in the box.", put(O("wind-up robot"), in_(O("box"))),
  scene=S(b("wind-up-robot_1", 0.35, 0.2), b("box_1", 0.7, -0.1), b("toy-robot_1", 0.35, -0.2)),
  out=["wind-up-robot_1", "box_1"], note="plonk X in Y = put in")

sec(H, "frame-conflict", "toy-repair")
I("The teddy bear on the right from my side and from the robot's side.",
  pick(O("teddy bear"), af=["rightmost"], conflict=("user", "robot")),
  scene=S(*row("teddy bear", 2, y0=0.2, dy=-0.4, size=SZ["teddy bear"])),
  out=["defer"], note="two views named for one side: a frame conflict")

sec(H, "cue-scope", "toy-repair")
I("Put the left toy car in the box, from the robot's side.",
  put(O("toy car"), in_(O("box")), af=["leftmost"], cue="robot"),
  scene=S(b("toy-car_1", 0.35, 0.2), b("toy-car_2", 0.35, -0.1), b("box_1", 0.7, -0.15)),
  out=["toy-car_1", "box_1"], note="a final cue holds for the whole sentence; robot left = +y")

sec(H, "attribute", "toy-repair")
I("the wooden train", pick(O("train", m="wood")),
  scene=S(b("train_1", 0.45, 0.2, material="plastic"), b("train_2", 0.45, -0.2, material="wood")),
  out=["train_2"], note="one wooden train")

sec(H, "comparative", "toy-repair")
I("the teddy bear that's smaller than the rag doll", pick(O("teddy bear"), A("smaller_than", O("rag doll"))),
  scene=S(b("rag-doll_1", 0.65, 0.0), b("teddy-bear_1", 0.4, 0.25, size=(0.3, 0.25, 0.35)),
          b("teddy-bear_2", 0.4, -0.25, size=(0.08, 0.06, 0.1))),
  out=["teddy-bear_2"], note="the doll is 1.5 l; teddy-bear_2 0.5 l, teddy-bear_1 26 l")

sec(H, "pronoun", "toy-repair")
I("Take the music box and set it on the shelf.", put(O("music box"), on(O("shelf"))),
  scene=S(b("music-box_1", 0.35, 0.2), b("shelf_1", 0.7, -0.1), b("tin_1", 0.35, -0.2)),
  out=["music-box_1", "shelf_1"], note="'it' = the held music box")

sec(H, "politeness", "toy-repair")
I("Would you be so kind as to hand me the glue pot", pick(O("glue pot")),
  scene=S(b("glue-pot_1", 0.5, 0.1), b("tin_1", 0.45, -0.2), b("tin_2", 0.65, -0.3)),
  out=["glue-pot_1"], note="request frame consumed; one glue pot")

sec(H, "typo", "toy-repair")
I("grab the wind-up robto", pick(O("wind-up robot")),
  scene=S(b("wind-up-robot_1", 0.45, 0.2), b("music-box_1", 0.45, -0.2)),
  out=["wind-up-robot_1"], note="'robto' is a typo of robot")

sec(H, "unparsed", "toy-repair")
I("the teddy bear with the missing eye", pick(O("teddy bear"), un=["missing eye"]),
  scene=S(*row("teddy bear", 2, y0=0.2, dy=-0.4, size=SZ["teddy bear"])),
  out=["defer"], note="a missing eye has no slot: reported, nothing runs")

sec(H, "relation", "toy-repair")
I("the tin soldier next to the music box", pick(O("tin soldier"), nxt(O("music box"))),
  scene=S(b("music-box_1", 0.5, 0.0), b("tin-soldier_1", 0.5, 0.07), b("tin-soldier_2", 0.5, -0.35)),
  out=["tin-soldier_1"], note="tin-soldier_1 stands 1.5 cm from the box's side; _2 is 0.3 m away")

sec(H, "region", "toy-repair")
I("Pick up the train from the front right corner of the bench.", pick(O("train"), on(T("front_right"))),
  scene=S(table(), b("train_1", 0.2, -0.4), b("train_2", 0.8, 0.35), cam=False),
  out=["train_1"], note="the bench is the table; robot frame: front = small x, right = -y")

sec(H, "verb-unsupported", "toy-repair")
I("Sew up the teddy bear.", err=True, scene=S(b("teddy-bear_1", 0.5, 0.0)), out=["defer"],
  note="sewing is no pick or place: an error")
I("Put the rag doll on the shelf and then wind up the music box.",
  put(O("rag doll"), on(O("shelf"))), top=["wind up the music box"],
  scene=S(b("rag-doll_1", 0.35, 0.2), b("shelf_1", 0.7, -0.1), b("music-box_1", 0.35, -0.2)),
  out=["rag-doll_1", "shelf_1"], note="the trailing unsupported step is reported; the put does not depend on it")

# ================================================================ laundry

sec(H, "plain", "laundry")
I("grab the lint roller", pick(O("lint roller")),
  scene=S(b("lint-roller_1", 0.5, 0.1), b("peg_1", 0.45, -0.15), b("peg_2", 0.45, -0.3)),
  out=["lint-roller_1"], note="one lint roller")
I("Detergent pod, please.", pick(O("detergent pod")),
  scene=S(b("detergent-pod_1", 0.45, 0.15), b("detergent-bottle_1", 0.5, -0.2)),
  out=["detergent-pod_1"], note="one pod beside a bottle of detergent")
I("hand me the hanger", pick(O("hanger")),
  scene=S(b("hanger_1", 0.4, 0.25), b("hanger_2", 0.4, -0.2)),
  out=["defer"], note="two identical hangers")

sec(H, "ordinal", "laundry")
I("the second peg from the right, from your side", pick(O("peg"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("peg", 4, y0=0.3, dy=-0.2, size=SZ["peg"])),
  out=["peg_3"], note="from your side = the robot cue; from the robot's right (-y) peg_4, then peg_3")

sec(H, "superlative", "laundry")
I("the biggest towel", pick(O("towel"), af=["largest"]),
  scene=S(b("towel_1", 0.4, 0.3, size=(0.2, 0.15, 0.03)), b("towel_2", 0.4, 0.0, size=(0.35, 0.25, 0.06)),
          b("towel_3", 0.4, -0.3, size=(0.25, 0.15, 0.04))),
  out=["towel_2"], note="towel_2 is the largest by far")
I("the sock closest to the hamper", pick(O("sock"), closest(O("hamper"))),
  scene=S(b("hamper_1", 0.75, -0.25), b("sock_1", 0.4, 0.3), b("sock_2", 0.4, -0.2)),
  out=["sock_2"], note="sock_2 is 0.35 m from the hamper centre, sock_1 0.65 m")

sec(H, "middle", "laundry")
I("the middle hanger", pick(O("hanger"), af=["middle"]),
  scene=S(*row("hanger", 3, x=0.5, y0=0.27, dy=-0.27, size=(0.4, 0.2, 0.02)), cam=False),
  out=["hanger_2"], note="three hangers side by side; hanger_2 in the middle")

sec(H, "negation", "laundry")
I("the sock that isn't in the basket", pick(O("sock"), in_(O("basket"), neg=True)),
  scene=S(b("basket_1", 0.65, 0.2), b("sock_1", 0.65, 0.2, z=0.03), b("sock_2", 0.4, -0.25)),
  out=["sock_2"], note="sock_1 lies inside the basket; sock_2 on the table")
I("Not the pink sock, the green one.", pick(O("sock", "green", ex=[O("sock", "pink")])),
  scene=S(b("sock_1", 0.4, 0.25, "pink"), b("sock_2", 0.4, 0.0, "green"), b("sock_3", 0.4, -0.25, "white")),
  out=["sock_2"], note="one green sock")

sec(H, "exclusion", "laundry")
I("put all the socks except the black ones in the hamper",
  put(O("sock", n="all", ex=[X("black")]), in_(O("hamper"))),
  scene=S(b("sock_1", 0.3, 0.3, "black"), b("sock_2", 0.3, 0.15, "white"), b("sock_3", 0.3, 0.0, "white"),
          b("sock_4", 0.3, -0.15, "black"), b("hamper_1", 0.75, -0.2)),
  out=[["sock_2", "sock_3"], "hamper_1", ["sock_2", "sock_3"], "hamper_1"], note="the two white socks go into the hamper")

sec(H, "other", "laundry")
I("Put the red sock in the basket and the other sock in the hamper.",
  put(O("sock", "red"), in_(O("basket"))), put(O("sock", other=True), in_(O("hamper"))),
  scene=S(b("sock_1", 0.3, 0.2, "red"), b("sock_2", 0.3, -0.05, "gray"), b("basket_1", 0.7, 0.3), b("hamper_1", 0.7, -0.25)),
  out=["sock_1", "basket_1", "sock_2", "hamper_1"], note="the other sock = the grey one")

sec(H, "correction", "laundry")
I("the pink sock, no, the green one", pick(O("sock", "green")),
  scene=S(b("sock_1", 0.4, 0.25, "pink"), b("sock_2", 0.4, 0.0, "green"), b("sock_3", 0.4, -0.25, "blue")),
  out=["sock_2"], note="the corrected colour holds; one green sock")

sec(H, "coordination", "laundry")
I("Put the detergent bottle and the fabric softener on the shelf.",
  put(O("detergent bottle"), on(O("shelf"))), put(O("fabric softener"), on(O("shelf"))),
  scene=S(b("detergent-bottle_1", 0.3, 0.25), b("fabric-softener_1", 0.3, 0.0), b("shelf_1", 0.72, -0.1),
          b("stain-remover_1", 0.35, -0.3)),
  out=["detergent-bottle_1", "shelf_1", "fabric-softener_1", "shelf_1"], note="both onto the one shelf")

sec(H, "plural", "laundry")
I("put the three towels on the shelf", put(O("towel", n=3), on(O("shelf"))),
  scene=S(b("towel_1", 0.3, 0.35), b("towel_2", 0.3, 0.1), b("towel_3", 0.3, -0.15), b("shelf_1", 0.75, -0.1,
          size=(0.4, 0.4, 0.03))),
  out=[["towel_1", "towel_2", "towel_3"], "shelf_1", ["towel_1", "towel_2", "towel_3"], "shelf_1",
       ["towel_1", "towel_2", "towel_3"], "shelf_1"], note="exactly three towels, each onto the shelf")

sec(H, "ellipsis", "laundry")
I("Put the white shirt in the laundry bag, the grey socks too.",
  put(O("shirt", "white"), in_(O("laundry bag"))), put(O("sock", "gray", n="all"), in_(DEST)),
  scene=S(b("shirt_1", 0.3, 0.25, "white"), b("shirt_2", 0.3, -0.05, "blue"), b("sock_1", 0.6, 0.35, "gray"),
          b("sock_2", 0.6, 0.2, "gray"), b("laundry-bag_1", 0.7, -0.2)),
  out=["shirt_1", "laundry-bag_1", ["sock_1", "sock_2"], "laundry-bag_1", ["sock_1", "sock_2"], "laundry-bag_1"],
  note="'too' = the same destination; both grey socks follow the shirt into the bag")

sec(H, "relation", "laundry")
I("the dryer sheet box behind the detergent bottle", pick(O("dryer sheet box"), behind(O("detergent bottle"))),
  scene=S(b("detergent-bottle_1", 0.45, 0.0), b("dryer-sheet-box_1", 0.65, 0.0), b("dryer-sheet-box_2", 0.45, 0.3),
          cam=False),
  out=["dryer-sheet-box_1"], note="robot frame only: behind = farther (+x) on the same line")

sec(H, "region", "laundry")
I("Put the towel on the back left of the table.", put(O("towel"), on(T("back_left"))),
  scene=S(table(), b("towel_1", 0.25, -0.3), b("sock_1", 0.3, 0.2), cam=False),
  out=["towel_1", "table_1"], note="robot frame only; one towel")

sec(H, "part", "laundry")
I("the sock in the left compartment of the hamper",
  pick(O("sock"), in_(O("compartment", part="left compartment", of=O("hamper")))),
  scene=S(b("hamper_1", 0.7, 0.0, graspable=False),
          b("compartment_1", 0.7, 0.1, part_of="hamper_1", part="left compartment", size=(0.4, 0.17, 0.45),
            z=0.225, receptacle=True, graspable=False),
          b("compartment_2", 0.7, -0.1, part_of="hamper_1", part="right compartment", size=(0.4, 0.17, 0.45),
            z=0.225, receptacle=True, graspable=False),
          b("sock_1", 0.7, 0.1, z=0.05), b("sock_2", 0.7, -0.1, z=0.05), b("sock_3", 0.3, 0.0)),
  out=["sock_1"], note="the hamper declares a left and a right compartment (names, not frame words); sock_1 lies in the left")

sec(H, "verb", "laundry")
I("Bung the stain remover in the basket.", put(O("stain remover"), in_(O("basket"))),
  scene=S(b("stain-remover_1", 0.35, 0.2), b("basket_1", 0.7, -0.1), b("detergent-bottle_1", 0.35, -0.2)),
  out=["stain-remover_1", "basket_1"], note="bung X in Y = put in")

sec(H, "verb-unsupported", "laundry")
I("Fold the towel.", err=True, scene=S(b("towel_1", 0.5, 0.0)), out=["defer"], note="folding is unsupported: an error")

sec(H, "cue-scope", "laundry")
I("From my side: the front peg into the laundry bag.",
  put(O("peg"), in_(O("laundry bag")), af=["frontmost"], cue="user"),
  scene=S(*col("peg", 2, y=0.2, x0=0.3, dx=0.3, size=SZ["peg"]), b("laundry-bag_1", 0.5, -0.25)),
  out=["peg_2", "laundry-bag_1"], note="from my side = user cue, read in the camera across the table: its front is +x (peg_2)")

sec(H, "frame-conflict", "laundry")
I("the left sock, as you see it and as I see it", pick(O("sock"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(*row("sock", 2, y0=0.2, dy=-0.4, size=SZ["sock"])),
  out=["defer"], note="README: 'as you see it' = robot cue; with the speaker's view too: a frame conflict")

sec(H, "typo", "laundry")
I("pass me the detergant bottle", pick(O("detergent bottle")),
  scene=S(b("detergent-bottle_1", 0.45, 0.2), b("fabric-softener_1", 0.45, -0.15)),
  out=["detergent-bottle_1"], note="'detergant' is a typo of detergent")

sec(H, "politeness", "laundry")
I("Hate to be a pain, but could you grab the laundry bag?", pick(O("laundry bag")),
  scene=S(b("laundry-bag_1", 0.55, 0.1), b("sock_1", 0.35, -0.2), b("sock_2", 0.35, -0.35)),
  out=["laundry-bag_1"], note="apology and request frame consumed; one laundry bag")

sec(H, "unparsed", "laundry")
I("the towel that's still damp", pick(O("towel"), un=["still damp"]),
  scene=S(*row("towel", 2, y0=0.2, dy=-0.4, size=SZ["towel"])),
  out=["defer"], note="dampness has no slot: reported")

sec(H, "attribute", "laundry")
I("grab the grey hanger", pick(O("hanger", "gray")),
  scene=S(b("hanger_1", 0.4, 0.25, "white"), b("hanger_2", 0.4, -0.2, "gray")),
  out=["hanger_2"], note="grey = gray; one grey hanger")

sec(H, "comparative", "laundry")
I("the towel bigger than the pillowcase", pick(O("towel"), A("larger_than", O("pillowcase"))),
  scene=S(b("pillowcase_1", 0.7, 0.0), b("towel_1", 0.35, 0.3, size=(0.4, 0.3, 0.06)),
          b("towel_2", 0.35, -0.3, size=(0.1, 0.08, 0.02))),
  out=["towel_1"], note="the pillowcase is 1.2 l; towel_1 7.2 l, towel_2 0.16 l")

sec(H, "pronoun", "laundry")
I("Pick up the stain remover and pop it back on the shelf.", put(O("stain remover"), on(O("shelf"))),
  scene=S(b("stain-remover_1", 0.35, 0.2), b("shelf_1", 0.7, -0.1), b("detergent-pod_1", 0.35, -0.2)),
  out=["stain-remover_1", "shelf_1"], note="'it' = the held stain remover; 'back' of return is consumed")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "toy-repair")
I("Put the music box on the shelf.", put(O("music box"), on(O("shelf"))),
  scene=S(b("music-box_1", 0.35, 0.2), b("teddy-bear_1", 0.35, -0.1), b("shelf_1", 0.72, -0.1)),
  out=["music-box_1", "shelf_1"], note="one music box")
I("hand me the glue pot", pick(O("glue pot")),
  scene=S(b("glue-pot_1", 0.5, -0.1), b("spring_1", 0.45, 0.2), b("spring_2", 0.6, 0.3)),
  out=["glue-pot_1"], note="one glue pot")
I("I need the spring", pick(O("spring")),
  scene=S(b("spring_1", 0.45, 0.2), b("spring_2", 0.45, -0.2)),
  out=["defer"], note="two identical springs")

sec(H, "plain", "laundry")
I("Put the detergent pod in the basket.", put(O("detergent pod"), in_(O("basket"))),
  scene=S(b("detergent-pod_1", 0.35, 0.2), b("detergent-bottle_1", 0.35, -0.1), b("basket_1", 0.72, -0.1)),
  out=["detergent-pod_1", "basket_1"], note="one pod; the bottle is another name")
I("can you get me the fabric softener", pick(O("fabric softener")),
  scene=S(b("fabric-softener_1", 0.5, 0.1), b("detergent-bottle_1", 0.45, -0.2)),
  out=["fabric-softener_1"], note="one fabric softener")
I("the lint roller please", pick(O("lint roller")),
  scene=S(b("lint-roller_1", 0.45, 0.2), b("lint-roller_2", 0.45, -0.2)),
  out=["defer"], note="two identical lint rollers")
