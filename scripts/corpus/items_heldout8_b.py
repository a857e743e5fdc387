"""heldout8, part B (author F12, ids 001-099 of each class, after part A's): voices
``pottery`` (a potter in a studio: glaze jars, bats, ribs, loop tools, a banding wheel, kiln
shelves, greenware) and ``sushi-counter`` (a sushi chef and the counter staff: soy dishes,
wasabi dishes, sake cups, nigiri, maki rolls, a geta board, bento boxes). Same rules and
conventions as part A (its docstring), plus:

- A "see the X?" / "you see the X?" question that introduces an object asks for no action by
  itself: it names the object a following "it" refers to.
- "the X for table four" / "for the couple at the end": who the object is for is a purpose
  aside the program cannot carry: reported from its first content word.
"""

from build import I, sec
from kit import *

H = "heldout8"
SZ = {
    "loop tool": (0.15, 0.02, 0.02), "trimming tool": (0.15, 0.02, 0.02), "needle tool": (0.14, 0.01, 0.01),
    "wire cutter": (0.3, 0.02, 0.01), "banding wheel": (0.25, 0.25, 0.08), "bat": (0.3, 0.3, 0.02),
    "glaze jar": (0.1, 0.1, 0.12), "vase": (0.1, 0.1, 0.2), "mug": (0.09, 0.09, 0.1), "rib": (0.1, 0.06, 0.005),
    "kiln shelf": (0.4, 0.4, 0.02), "bucket": (0.25, 0.25, 0.3), "teapot": (0.18, 0.13, 0.13),
    "lid": (0.07, 0.07, 0.02), "slip jug": (0.12, 0.12, 0.2), "sink": (0.4, 0.35, 0.15), "shelf": (0.4, 0.2, 0.03),
    "spray bottle": (0.07, 0.07, 0.22), "tamago": (0.06, 0.03, 0.03), "soy dish": (0.08, 0.08, 0.02),
    "wasabi dish": (0.06, 0.06, 0.02), "chopsticks": (0.22, 0.03, 0.01), "nigiri plate": (0.22, 0.1, 0.02),
    "maki roll": (0.05, 0.05, 0.05), "sake cup": (0.05, 0.05, 0.05), "chopstick rest": (0.05, 0.02, 0.02),
    "bento box": (0.2, 0.15, 0.06), "sauce bottle": (0.05, 0.05, 0.15), "salmon nigiri": (0.06, 0.03, 0.03),
    "tuna nigiri": (0.06, 0.03, 0.03), "eel nigiri": (0.06, 0.03, 0.03), "tea cup": (0.08, 0.08, 0.08),
    "gari": (0.05, 0.05, 0.02), "geta": (0.3, 0.15, 0.04), "tub": (0.4, 0.3, 0.15), "sake bottle": (0.07, 0.07, 0.2),
    "compartment": (0.08, 0.12, 0.04), "sushi knife": (0.25, 0.04, 0.02), "paring knife": (0.18, 0.03, 0.02),
    "plate": (0.2, 0.2, 0.02), "tray": (0.3, 0.22, 0.03), "rice paddle": (0.2, 0.06, 0.02),
    "rack": (0.4, 0.3, 0.5),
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


# ================================================================ pottery

sec(H, "plain", "pottery")
I("Okay so, grab me the loop tool.", pick(O("loop tool")),
  scene=S(b("loop-tool_1", 0.45, 0.1), b("trimming-tool_1", 0.45, -0.15), b("trimming-tool_2", 0.6, 0.3)),
  out=["loop-tool_1"], note="one loop tool; trimming tools are another tool")
I("pass the sponge", pick(O("sponge")),
  scene=S(b("sponge_1", 0.45, 0.2), b("sponge_2", 0.5, -0.2), b("bucket_1", 0.75, 0.0)),
  out=["defer"], note="two identical sponges on the table, neither told apart")
I("The banding wheel, please.", pick(O("banding wheel")),
  scene=S(b("banding-wheel_1", 0.5, 0.2), b("bat_1", 0.5, -0.2, receptacle=True)),
  out=["banding-wheel_1"], note="one banding wheel")

sec(H, "ordinal", "pottery")
I("the third bowl from the left", pick(O("bowl"), af=[("leftmost", 3)]),
  scene=S(*row("bowl", 4, y0=0.36, dy=-0.24), cam=False),
  out=["bowl_3"], note="robot frame only: from the left (+y) bowl_1, _2, then _3")
I("Last mug on the right, that's the one.", pick(O("mug"), af=["rightmost"]),
  scene=S(*row("mug", 3, y0=0.25, dy=-0.25), cam=False),
  out=["mug_3"], note="README: the last X on the right = rightmost; robot frame only")

sec(H, "superlative", "pottery")
I("Could I get the tallest vase", pick(O("vase"), af=["tallest"]),
  scene=S(b("vase_1", 0.45, 0.25, size=(0.1, 0.1, 0.18)), b("vase_2", 0.45, 0.0, size=(0.09, 0.09, 0.3)),
          b("vase_3", 0.45, -0.25, size=(0.12, 0.12, 0.12))),
  out=["vase_2"], note="vase_2 is 0.30 m tall, the others 0.18 and 0.12")
I("the rib farthest from the banding wheel", pick(O("rib"), farthest(O("banding wheel"))),
  scene=S(b("banding-wheel_1", 0.6, 0.25), b("rib_1", 0.45, 0.05), b("rib_2", 0.4, -0.3)),
  out=["rib_2"], note="rib_2 is 0.60 m from the wheel, rib_1 0.25 m")

sec(H, "middle", "pottery")
I("middle glaze jar", pick(O("glaze jar"), af=["middle"]),
  scene=S(*row("glaze jar", 3, y0=0.22, dy=-0.22, size=SZ["glaze jar"]), cam=False),
  out=["glaze-jar_2"], note="three jars in a row; glaze-jar_2 is between the others")

sec(H, "negation", "pottery")
I("the sponge that isn't in the bucket", pick(O("sponge"), in_(O("bucket"), neg=True)),
  scene=S(b("bucket_1", 0.65, 0.2), b("sponge_1", 0.65, 0.2, z=0.05), b("sponge_2", 0.4, -0.2)),
  out=["sponge_2"], note="sponge_1 lies inside the bucket; sponge_2 on the table")
I("The mug, not the glazed one.", pick(O("mug"), un=["glazed"]),
  scene=S(b("mug_1", 0.45, 0.2), b("mug_2", 0.45, -0.2)),
  out=["defer"], note="'glazed' has no attribute key: the negated modifier is reported (README), nothing runs")

sec(H, "exclusion", "pottery")
I("All the bowls except the blue one onto the kiln shelf.",
  put(O("bowl", n="all", ex=[X("blue")]), on(O("kiln shelf"))),
  scene=S(b("bowl_1", 0.35, 0.3, "blue"), b("bowl_2", 0.35, 0.1, "white"), b("bowl_3", 0.35, -0.1, "white"),
          b("kiln-shelf_1", 0.75, -0.2, receptacle=True)),
  out=[["bowl_2", "bowl_3"], "kiln-shelf_1", ["bowl_2", "bowl_3"], "kiln-shelf_1"],
  note="the two white bowls each go onto the kiln shelf")

sec(H, "other", "pottery")
I("Put the small vase on the bat and the other vase on the shelf.",
  put(O("vase", s="small"), on(O("bat"))), put(O("vase", other=True), on(O("shelf"))),
  scene=S(b("vase_1", 0.35, 0.25, size_attr="small", size=(0.08, 0.08, 0.12)),
          b("vase_2", 0.35, -0.05, size_attr="large", size=(0.12, 0.12, 0.25)),
          b("bat_1", 0.7, 0.25, receptacle=True), b("shelf_1", 0.7, -0.2)),
  out=["vase_1", "bat_1", "vase_2", "shelf_1"], note="the other vase = the large one")

sec(H, "correction", "pottery")
I("the wire cutter, oh wait, I mean the needle tool", pick(O("needle tool")),
  scene=S(b("wire-cutter_1", 0.45, 0.25), b("needle-tool_1", 0.45, -0.05), b("loop-tool_1", 0.6, -0.3)),
  out=["needle-tool_1"], note="the corrected name holds; one needle tool")

sec(H, "coordination", "pottery")
I("Put the rib and the sponge in the bucket.", put(O("rib"), in_(O("bucket"))), put(O("sponge"), in_(O("bucket"))),
  scene=S(b("rib_1", 0.35, 0.25), b("sponge_1", 0.35, -0.05), b("bucket_1", 0.7, -0.2), b("loop-tool_1", 0.45, 0.4)),
  out=["rib_1", "bucket_1", "sponge_1", "bucket_1"], note="one rib, one sponge, both into the bucket")

sec(H, "plural", "pottery")
I("both glaze jars onto the tray", put(O("glaze jar", n=2), on(O("tray"))),
  scene=S(b("glaze-jar_1", 0.35, 0.25), b("glaze-jar_2", 0.35, 0.05), b("tray_1", 0.7, -0.15), b("mug_1", 0.35, -0.25)),
  out=[["glaze-jar_1", "glaze-jar_2"], "tray_1", ["glaze-jar_1", "glaze-jar_2"], "tray_1"],
  note="exactly two glaze jars; each onto the tray")

sec(H, "ellipsis", "pottery")
I("Move the teapot onto the kiln shelf, then the lid as well.",
  put(O("teapot"), on(O("kiln shelf"))), put(O("lid"), on(DEST)),
  scene=S(b("teapot_1", 0.35, 0.25), b("lid_1", 0.35, -0.05), b("kiln-shelf_1", 0.72, -0.1, receptacle=True),
          b("mug_1", 0.4, -0.3)),
  out=["teapot_1", "kiln-shelf_1", "lid_1", "kiln-shelf_1"], note="'as well' = onto the same kiln shelf")

sec(H, "relation", "pottery")
I("the trimming tool to the left of the banding wheel", pick(O("trimming tool"), left(O("banding wheel"))),
  scene=S(b("banding-wheel_1", 0.5, 0.0), b("trimming-tool_1", 0.5, 0.25), b("trimming-tool_2", 0.5, -0.25), cam=False),
  out=["trimming-tool_1"], note="robot frame only: left = +y of the wheel")

sec(H, "region", "pottery")
I("Put the mug in the middle of the table.", put(O("mug"), on(T("center"))),
  scene=S(table(), b("mug_1", 0.3, 0.3), b("bowl_1", 0.3, -0.3), b("bowl_2", 0.8, 0.3)),
  out=["mug_1", "table_1"], note="the table centre is frame-free; one mug")

sec(H, "part", "pottery")
I("the bowl on the top shelf of the rack", pick(O("bowl"), on(O("shelf", part="top shelf", of=O("rack")))),
  scene=S(b("rack_1", 0.7, 0.0, graspable=False),
          b("shelf_1", 0.7, 0.0, part_of="rack_1", part="top shelf", size=(0.4, 0.3, 0.02), z=0.4, graspable=False),
          b("shelf_2", 0.7, 0.0, part_of="rack_1", part="bottom shelf", size=(0.4, 0.3, 0.02), z=0.1, graspable=False),
          b("bowl_1", 0.7, 0.05, z=0.44), b("bowl_2", 0.7, -0.05, z=0.14)),
  out=["bowl_1"], note="the rack declares a top and a bottom shelf; bowl_1 rests on the top one (z 0.41)")

sec(H, "unparsed", "pottery")
I("Grab the leather hard mug.", pick(O("mug"), un=["leather hard"]),
  scene=S(b("mug_1", 0.45, 0.2), b("mug_2", 0.45, -0.2)),
  out=["defer"], note="'leather hard' (a drying state) has no slot: reported")

sec(H, "verb-unsupported", "pottery")
I("Switch the kiln on.", err=True, scene=S(b("kiln_1", 0.7, 0.0, size=(0.4, 0.4, 0.5), graspable=False)),
  out=["defer"], note="switching on is no pick or place: an error")

sec(H, "attribute", "pottery")
I("the metal rib", pick(O("rib", m="metal")),
  scene=S(b("rib_1", 0.45, 0.2, material="metal"), b("rib_2", 0.45, -0.2, material="wood")),
  out=["rib_1"], note="one metal rib, one wooden")

sec(H, "comparative", "pottery")
I("the bowl that's bigger than the plate", pick(O("bowl"), A("larger_than", O("plate"))),
  scene=S(b("plate_1", 0.6, 0.0), b("bowl_1", 0.4, 0.3, size=(0.28, 0.28, 0.11)), b("bowl_2", 0.4, -0.3, size=(0.08, 0.08, 0.04))),
  out=["bowl_1"], note="by volume: bowl_1 8.6 l, plate 0.8 l, bowl_2 0.26 l")

sec(H, "typo", "pottery")
I("hand me the bandng wheel", pick(O("banding wheel")),
  scene=S(b("banding-wheel_1", 0.5, 0.2), b("bat_1", 0.45, -0.2, receptacle=True), b("bat_2", 0.8, -0.2, receptacle=True)),
  out=["banding-wheel_1"], note="'bandng' is a typo of banding; one banding wheel")

sec(H, "politeness", "pottery")
I("If you would, pop the slip jug by the sink, much appreciated.", put(O("slip jug"), near(O("sink"))),
  scene=S(b("slip-jug_1", 0.35, -0.2), b("sink_1", 0.7, 0.2), b("glaze-jar_1", 0.35, 0.2)),
  out=["slip-jug_1", "sink_1"], note="frame and closer consumed; 'by the sink' = near it")

sec(H, "pronoun", "pottery")
I("That glaze jar, the blue one, put it on the shelf.", put(O("glaze jar", "blue"), on(O("shelf"))),
  scene=S(b("glaze-jar_1", 0.35, 0.2, "blue"), b("glaze-jar_2", 0.35, -0.05, "green"), b("shelf_1", 0.7, -0.15)),
  out=["glaze-jar_1", "shelf_1"], note="'it' = the blue glaze jar just described")

# ================================================================ sushi-counter

sec(H, "plain", "sushi-counter")
I("Soy dish, onegai.", pick(O("soy dish")),
  scene=S(b("soy-dish_1", 0.45, 0.1), b("wasabi-dish_1", 0.45, -0.15), b("wasabi-dish_2", 0.6, 0.3)),
  out=["soy-dish_1"], note="'onegai' is politeness; one soy dish")
I("can you pass the chopsticks", pick(O("chopsticks")),
  scene=S(b("chopsticks_1", 0.45, 0.2), b("chopsticks_2", 0.45, -0.2)),
  out=["defer"], note="two identical pairs of chopsticks: which one is not said")
I("Hai, the tamago now please.", pick(O("tamago")),
  scene=S(b("tamago_1", 0.5, 0.0), b("salmon-nigiri_1", 0.45, 0.25), b("tuna-nigiri_1", 0.45, -0.25)),
  out=["tamago_1"], note="'hai' and the trailing 'now' are consumed; one tamago")

sec(H, "ordinal", "sushi-counter")
I("the second nigiri plate from the right", pick(O("nigiri plate"), af=[("rightmost", 2)]),
  scene=S(*row("nigiri plate", 3, y0=0.25, dy=-0.25, size=SZ["nigiri plate"]), cam=False),
  out=["nigiri-plate_2"], note="robot frame only: from the right (-y) _3, then _2")
I("Give me the first maki roll.", pick(O("maki roll"), af=["first"]),
  scene=S(*row("maki roll", 3, y0=0.2, dy=-0.2, size=SZ["maki roll"]), cam=False),
  out=["defer"], note="'first' names no end: the row's two ends give different rolls")

sec(H, "superlative", "sushi-counter")
I("the biggest sake cup", pick(O("sake cup"), af=["largest"]),
  scene=S(b("sake-cup_1", 0.45, 0.2, size=(0.05, 0.05, 0.05)), b("sake-cup_2", 0.45, 0.0, size=(0.08, 0.08, 0.07)),
          b("sake-cup_3", 0.45, -0.2, size=(0.04, 0.04, 0.04))),
  out=["sake-cup_2"], note="sake-cup_2 has the largest volume")
I("chopstick rest closest to me", pick(O("chopstick rest"), af=["frontmost"], cue="user"),
  scene=S(*col("chopstick rest", 2, y=0.0, x0=0.3, dx=0.3, size=SZ["chopstick rest"])),
  out=["chopstick-rest_2"], note="README: nearest me = frontmost, user cue; no posed user: the camera across the table, "
      "whose front is +x: chopstick-rest_2 (x 0.6)")

sec(H, "middle", "sushi-counter")
I("pass me the bento box in the middle", pick(O("bento box"), af=["middle"]),
  scene=S(*row("bento box", 3, y0=0.25, dy=-0.25, size=SZ["bento box"]), cam=False),
  out=["bento-box_2"], note="three boxes in a row; bento-box_2 in the middle")

sec(H, "negation", "sushi-counter")
I("Not the red sauce bottle, give me the other sauce bottle.",
  pick(O("sauce bottle", ex=[O("sauce bottle", "red")])),
  scene=S(b("sauce-bottle_1", 0.45, 0.2, "red"), b("sauce-bottle_2", 0.45, -0.2, "black")),
  out=["sauce-bottle_2"], note="README: a contrast word beside a negation adds no other flag; the black one is left")

sec(H, "exclusion", "sushi-counter")
I("All the nigiri but the tuna ones onto the plate.",
  put(O("nigiri", n="all", ex=[O("tuna nigiri")]), on(O("plate"))),
  scene=S(b("salmon-nigiri_1", 0.35, 0.3), b("eel-nigiri_1", 0.35, 0.15), b("tuna-nigiri_1", 0.35, 0.0),
          b("tuna-nigiri_2", 0.35, -0.15), b("plate_1", 0.7, -0.1)),
  out=[["salmon-nigiri_1", "eel-nigiri_1"], "plate_1", ["salmon-nigiri_1", "eel-nigiri_1"], "plate_1"],
  note="'nigiri' is the general head of every nigiri label; the tuna ones are excluded")

sec(H, "other", "sushi-counter")
I("Put the green tea cup on the tray and the other tea cup in the sink.",
  put(O("tea cup", "green"), on(O("tray"))), put(O("tea cup", other=True), in_(O("sink"))),
  scene=S(b("tea-cup_1", 0.35, 0.25, "green"), b("tea-cup_2", 0.35, -0.05, "white"), b("tray_1", 0.72, 0.3),
          b("sink_1", 0.72, -0.25)),
  out=["tea-cup_1", "tray_1", "tea-cup_2", "sink_1"], note="the other tea cup = the white one")

sec(H, "correction", "sushi-counter")
I("Put the gari on the plate, no, on the geta.", put(O("gari"), on(O("geta"))),
  scene=S(b("gari_1", 0.35, 0.0), b("plate_1", 0.7, 0.25), b("geta_1", 0.7, -0.2, receptacle=True)),
  out=["gari_1", "geta_1"], note="the destination is corrected to the geta")

sec(H, "coordination", "sushi-counter")
I("Soy dish and wasabi dish onto the tray, onegaishimasu.",
  put(O("soy dish"), on(O("tray"))), put(O("wasabi dish"), on(O("tray"))),
  scene=S(b("soy-dish_1", 0.35, 0.25), b("wasabi-dish_1", 0.35, 0.0), b("tray_1", 0.7, -0.15), b("sake-cup_1", 0.35, -0.3)),
  out=["soy-dish_1", "tray_1", "wasabi-dish_1", "tray_1"], note="terse coordinated put onto one tray")

sec(H, "plural", "sushi-counter")
I("the two sake cups into the tub", put(O("sake cup", n=2), in_(O("tub"))),
  scene=S(b("sake-cup_1", 0.35, 0.25), b("sake-cup_2", 0.35, 0.1), b("tub_1", 0.7, -0.15), b("tea-cup_1", 0.35, -0.25)),
  out=[["sake-cup_1", "sake-cup_2"], "tub_1", ["sake-cup_1", "sake-cup_2"], "tub_1"], note="exactly two sake cups")
I("grab all the maki rolls", pick(O("maki roll", n="all")),
  scene=S(*row("maki roll", 3, y0=0.2, dy=-0.2, size=SZ["maki roll"])),
  out=[["maki-roll_1", "maki-roll_2", "maki-roll_3"], "defer"], note="one gripper: one roll is picked, the next waits")

sec(H, "ellipsis", "sushi-counter")
I("Put the salmon nigiri on the geta and the tuna nigiri to its right.",
  put(O("salmon nigiri"), on(O("geta"))), put(O("tuna nigiri"), right(DEST)),
  scene=S(b("salmon-nigiri_1", 0.35, 0.2), b("tuna-nigiri_1", 0.35, -0.05), b("geta_1", 0.7, 0.1, receptacle=True),
          b("eel-nigiri_1", 0.3, -0.3), cam=False),
  out=["salmon-nigiri_1", "geta_1", "tuna-nigiri_1", "geta_1"], note="'to its right' = right of the previous destination")

sec(H, "relation", "sushi-counter")
I("the sake cup in front of the sake bottle", pick(O("sake cup"), front(O("sake bottle"))),
  scene=S(b("sake-bottle_1", 0.6, 0.0), b("sake-cup_1", 0.45, 0.0), b("sake-cup_2", 0.6, 0.25), cam=False),
  out=["sake-cup_1"], note="robot frame only: in front = nearer the robot (-x) on the same line")

sec(H, "region", "sushi-counter")
I("Put the bento box on the left side of the counter.", put(O("bento box"), on(T("left"))),
  scene=S(table(), b("bento-box_1", 0.35, -0.3), b("tea-cup_1", 0.5, 0.0), cam=False),
  out=["bento-box_1", "table_1"], note="the counter is the table; robot frame only")

sec(H, "part", "sushi-counter")
I("Put the gari in the small compartment of the bento box.",
  put(O("gari"), in_(O("compartment", part="small compartment", of=O("bento box")))),
  scene=S(b("gari_1", 0.35, -0.2), b("bento-box_1", 0.65, 0.15, size=(0.25, 0.2, 0.06)),
          b("compartment_1", 0.6, 0.15, part_of="bento-box_1", part="small compartment", size=(0.08, 0.12, 0.04),
            receptacle=True, graspable=False),
          b("compartment_2", 0.72, 0.15, part_of="bento-box_1", part="big compartment", size=(0.12, 0.18, 0.04),
            receptacle=True, graspable=False)),
  out=["gari_1", "compartment_1"], note="the bento box declares a small and a big compartment")

sec(H, "multiword", "sushi-counter")
I("Pass me the sushi knife.", pick(O("sushi knife")),
  scene=S(b("sushi-knife_1", 0.45, 0.2), b("paring-knife_1", 0.45, -0.1), b("rice-paddle_1", 0.6, -0.3)),
  out=["sushi-knife_1"], note="a paring knife is no sushi knife")

sec(H, "attribute", "sushi-counter")
I("the black soy dish", pick(O("soy dish", "black")),
  scene=S(b("soy-dish_1", 0.45, 0.2, "white"), b("soy-dish_2", 0.45, -0.2, "black")),
  out=["soy-dish_2"], note="one black soy dish")

sec(H, "comparative", "sushi-counter")
I("the plate smaller than the geta", pick(O("plate"), A("smaller_than", O("geta"))),
  scene=S(b("geta_1", 0.65, 0.0, receptacle=True), b("plate_1", 0.4, 0.3, size=(0.1, 0.1, 0.015)),
          b("plate_2", 0.35, -0.3, size=(0.4, 0.4, 0.03))),
  out=["plate_1"], note="the geta is 1.8 l; plate_1 0.15 l, plate_2 4.8 l")

sec(H, "cue-scope", "sushi-counter")
I("From the camera's point of view, take the right sake cup and put it on the tray.",
  put(O("sake cup"), on(O("tray")), af=["rightmost"], cue="camera"),
  scene=S(b("sake-cup_1", 0.4, 0.2), b("sake-cup_2", 0.4, -0.2), b("tray_1", 0.7, 0.0)),
  out=["sake-cup_1", "tray_1"], note="the camera's right is the robot's left (+y): sake-cup_1; the cue holds for both steps")

sec(H, "frame-conflict", "sushi-counter")
I("the maki roll on my left and on your left", pick(O("maki roll"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("maki roll", 2, y0=0.2, dy=-0.4, size=SZ["maki roll"])),
  out=["defer"], note="two views for one side: a frame conflict")

sec(H, "verb", "sushi-counter")
I("Nestle the maki roll in the bento box.", put(O("maki roll"), in_(O("bento box"))),
  scene=S(b("maki-roll_1", 0.35, 0.2), b("bento-box_1", 0.7, -0.1), b("tamago_1", 0.35, -0.2)),
  out=["maki-roll_1", "bento-box_1"], note="nestle X in Y = put in")

sec(H, "verb-unsupported", "sushi-counter")
I("Slice the maki roll.", err=True, scene=S(b("maki-roll_1", 0.5, 0.0)), out=["defer"],
  note="slicing is no pick or place: an error")
I("pour some soy into the dish", err=True, scene=S(b("soy-dish_1", 0.5, 0.0), b("sauce-bottle_1", 0.5, 0.2)),
  out=["defer"], note="pouring is unsupported: an error")

sec(H, "typo", "sushi-counter")
I("the wasbi dish please", pick(O("wasabi dish")),
  scene=S(b("wasabi-dish_1", 0.45, 0.2), b("soy-dish_1", 0.45, -0.2), b("soy-dish_2", 0.6, 0.0)),
  out=["wasabi-dish_1"], note="'wasbi' is a typo of wasabi")

sec(H, "pronoun", "sushi-counter")
I("See the tamago? Put it on the plate.", put(O("tamago"), on(O("plate"))),
  scene=S(b("tamago_1", 0.35, 0.2), b("plate_1", 0.7, -0.1), b("tuna-nigiri_1", 0.35, -0.2)),
  out=["tamago_1", "plate_1"], note="the question introduces the tamago; 'it' is it, held")

sec(H, "unparsed", "sushi-counter")
I("Dozo, the green tea cup for table four.", pick(O("tea cup", "green"), un=["table four"]),
  scene=S(b("tea-cup_1", 0.45, 0.2, "green"), b("tea-cup_2", 0.45, -0.2, "white")),
  out=["defer"], note="who the cup is for has no slot: reported, the pick does not run")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "pottery")
I("Put the loop tool in the bucket.", put(O("loop tool"), in_(O("bucket"))),
  scene=S(b("loop-tool_1", 0.35, 0.2), b("trimming-tool_1", 0.35, -0.1), b("bucket_1", 0.7, -0.15)),
  out=["loop-tool_1", "bucket_1"], note="one loop tool")
I("grab the spray bottle", pick(O("spray bottle")),
  scene=S(b("spray-bottle_1", 0.5, 0.1), b("glaze-jar_1", 0.45, -0.2), b("glaze-jar_2", 0.6, -0.3)),
  out=["spray-bottle_1"], note="one spray bottle")
I("the teapot, please", pick(O("teapot")),
  scene=S(b("teapot_1", 0.45, 0.2), b("teapot_2", 0.45, -0.2)),
  out=["defer"], note="two identical teapots")

sec(H, "plain", "sushi-counter")
I("Rice paddle, onegai.", pick(O("rice paddle")),
  scene=S(b("rice-paddle_1", 0.5, 0.1), b("sushi-knife_1", 0.45, -0.2)),
  out=["rice-paddle_1"], note="one rice paddle")
I("put the sake bottle on the tray", put(O("sake bottle"), on(O("tray"))),
  scene=S(b("sake-bottle_1", 0.35, 0.2), b("sake-cup_1", 0.35, -0.1), b("tray_1", 0.7, -0.1)),
  out=["sake-bottle_1", "tray_1"], note="one sake bottle; the tray takes it")
I("The chopstick rest, please.", pick(O("chopstick rest")),
  scene=S(b("chopstick-rest_1", 0.45, 0.2), b("chopstick-rest_2", 0.45, -0.2)),
  out=["defer"], note="two identical chopstick rests")
