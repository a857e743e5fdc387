"""heldout7, part B (author F10, ids 001-099 of each class): voices ``cocktail-bar`` (a
bartender mid-shift: jiggers, shaker tins, bar spoons, coupes, highballs, bitters bottles,
garnish trays, a bar mat; clipped, slangy) and ``photo-studio`` (a photographer on set:
lenses, lens caps, memory cards, reflectors, a light meter, props on a riser; "camera left" /
"camera right"). Frames, scenes and the conventions beyond data/corpus/README.md: see
``items_heldout7_a.py``'s docstring (one list for parts A-C).
"""

from build import I, sec
from kit import *

H = "heldout7"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "jigger": (0.05, 0.05, 0.09), "bar spoon": (0.3, 0.02, 0.01), "muddler": (0.22, 0.03, 0.03),
    "shaker": (0.09, 0.09, 0.2), "strainer": (0.1, 0.08, 0.03), "lime wedge": (0.05, 0.03, 0.03),
    "lemon twist": (0.06, 0.02, 0.01), "highball glass": (0.07, 0.07, 0.15), "ice bucket": (0.18, 0.18, 0.2),
    "bar mat": (0.45, 0.15, 0.01), "bitters bottle": (0.05, 0.05, 0.13), "coupe": (0.1, 0.1, 0.15),
    "syrup bottle": (0.07, 0.07, 0.2), "bar towel": (0.2, 0.15, 0.03), "napkin": (0.12, 0.12, 0.01),
    "ramekin": (0.08, 0.08, 0.04), "board": (0.3, 0.2, 0.02), "garnish tray": (0.12, 0.32, 0.05),
    "compartment": (0.09, 0.1, 0.04), "simple syrup": (0.07, 0.07, 0.2), "honey syrup": (0.07, 0.07, 0.2),
    "hawthorne strainer": (0.1, 0.08, 0.03), "julep strainer": (0.09, 0.07, 0.02), "mug": (0.09, 0.09, 0.1),
    "shaker tin": (0.1, 0.1, 0.18), "mixing glass": (0.09, 0.09, 0.14), "rye": (0.08, 0.08, 0.3),
    "bourbon": (0.08, 0.08, 0.3), "gin": (0.08, 0.08, 0.3), "peeler": (0.15, 0.04, 0.02),
    "grenadine bottle": (0.06, 0.06, 0.2), "ice scoop": (0.18, 0.08, 0.05), "highball": (0.07, 0.07, 0.15),
    "light meter": (0.06, 0.03, 0.12), "lens": (0.08, 0.08, 0.09), "lens cap": (0.06, 0.06, 0.01),
    "memory card": (0.03, 0.02, 0.003), "card wallet": (0.1, 0.07, 0.02), "lens cloth": (0.15, 0.15, 0.005),
    "reflector": (0.3, 0.3, 0.02), "candle": (0.05, 0.05, 0.15), "camera body": (0.14, 0.08, 0.1),
    "flash": (0.07, 0.06, 0.12), "battery": (0.05, 0.03, 0.02), "charger": (0.15, 0.1, 0.03),
    "camera bag": (0.4, 0.25, 0.2), "blower": (0.05, 0.05, 0.12), "vase": (0.1, 0.1, 0.25),
    "riser": (0.3, 0.3, 0.1), "tripod": (0.5, 0.1, 0.1), "lens hood": (0.08, 0.08, 0.05),
    "fruit bowl": (0.22, 0.22, 0.08), "tray": (0.3, 0.22, 0.03), "ring light": (0.35, 0.35, 0.04),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object whose category comes from the id; sizes from SZ when listed."""
    cat = kw.pop("cat", None) or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, cat=cat, **kw)


def table() -> dict:
    """The work surface as an object (top at z = 0), for table regions."""
    return o("table_1", 0.55, 0.0, cat="table", size=(1.0, 1.2, 0.02), z=-0.01, graspable=False)


# ================================================================ cocktail-bar

sec(H, "plain", "cocktail-bar")
I("grab me the jigger", pick(O("jigger")),
  scene=S(b("jigger_1", 0.45, 0.15, "silver"), b("jigger_2", 0.45, -0.15, "gold"), b("muddler_1", 0.65, 0.1)),
  out=["defer"], note="two jiggers (silver, gold) and no colour said: ambiguous")
I("drop the lime wedge in the highball glass", put(O("lime wedge"), in_(O("highball glass"))),
  scene=S(b("lime-wedge_1", 0.35, 0.2), b("lemon-twist_1", 0.35, -0.05), b("highball-glass_1", 0.6, -0.2)),
  out=["lime-wedge_1", "highball-glass_1"], note="one lime wedge, one highball glass it fits in")
I("Pass the shaker, cheers", pick(O("shaker")),
  scene=S(b("shaker_1", 0.5, 0.0, "silver"), b("shaker_2", 0.45, -0.25, "silver"), b("strainer_1", 0.4, 0.3)),
  out=["defer"], note="two identical shakers: ambiguous")
I("put the ice bucket on the bar mat yeah", put(O("ice bucket"), on(O("bar mat"))),
  scene=S(b("ice-bucket_1", 0.35, 0.15, "silver"), b("bar-mat_1", 0.65, -0.05, "black", receptacle=True),
          b("shaker_1", 0.35, -0.3)),
  out=["ice-bucket_1", "bar-mat_1"], note="the mat carries well over 30 % of the bucket; 'yeah' is a filler")

sec(H, "ordinal", "cocktail-bar")
I("the third bottle of bitters from the left", pick(O("bitters bottle"), af=[("leftmost", 3)]),
  scene=S(*[b(f"bitters-bottle_{i + 1}", 0.5, 0.3 - 0.16 * i) for i in range(4)], cam=False),
  out=["bitters-bottle_3"], note="a bottle of bitters = bitters bottle; robot frame only: third from its left")
I("gimme the 2nd coupe from your right", pick(O("coupe"), af=[("rightmost", 2)], cue="robot"),
  scene=S(b("coupe_1", 0.5, 0.25), b("coupe_2", 0.5, 0.0), b("coupe_3", 0.5, -0.25)),
  out=["coupe_2"], note="'your right' = the robot's: coupe_3 is its rightmost, coupe_2 the second")

sec(H, "superlative", "cocktail-bar")
I("the jigger nearest the ice bucket", pick(O("jigger"), closest(O("ice bucket"))),
  scene=S(b("ice-bucket_1", 0.6, 0.2), b("jigger_1", 0.6, 0.05), b("jigger_2", 0.4, -0.3)),
  out=["jigger_1"], note="jigger_1 is 3 cm from the bucket, jigger_2 half a metre")
I("grab the tallest of the syrup bottles", pick(O("syrup bottle"), af=["tallest"]),
  scene=S(b("syrup-bottle_1", 0.45, 0.25, size=(0.07, 0.07, 0.15)), b("syrup-bottle_2", 0.45, 0.0,
          size=(0.07, 0.07, 0.28)), b("syrup-bottle_3", 0.45, -0.25, size=(0.07, 0.07, 0.2))),
  out=["syrup-bottle_2"], note="heights 15, 28, 20 cm")

sec(H, "middle", "cocktail-bar")
I("the middle highball glass", pick(O("highball glass"), af=["middle"]),
  scene=S(*col("highball glass", 3, y=0.05, x0=0.35, dx=0.16, size=SZ["highball glass"])),
  out=["highball-glass_2"], note="three glasses in a line away from the robot: the middle one in every frame")

sec(H, "negation", "cocktail-bar")
I("the bar spoon that's not on the bar mat", pick(O("bar spoon"), on(O("bar mat"), neg=True)),
  scene=S(b("bar-mat_1", 0.6, 0.1, receptacle=True), b("bar-spoon_1", 0.6, 0.1, z=0.015),
          b("bar-spoon_2", 0.4, -0.3)),
  out=["bar-spoon_2"], note="bar-spoon_1 lies on the mat, bar-spoon_2 on the bar")
I("not the gold shaker, the other shaker", pick(O("shaker", ex=[O("shaker", "gold")])),
  scene=S(b("shaker_1", 0.45, 0.2, "gold"), b("shaker_2", 0.45, -0.2, "silver")),
  out=["shaker_2"], note="one phrase with an exclusion: the silver shaker")

sec(H, "exclusion", "cocktail-bar")
I("any of the highballs except the blue one", pick(O("highball", ex=[X("blue")])),
  scene=S(b("highball_1", 0.45, 0.2, "blue"), b("highball_2", 0.45, -0.1, "green"), b("coupe_1", 0.65, 0.25)),
  out=["highball_2"], note="two highballs, the blue one excluded")

sec(H, "other", "cocktail-bar")
I("put the small lime on the board and the other lime in the bowl",
  put(O("lime", s="small"), on(O("board"))), put(O("lime", other=True), in_(O("bowl"))),
  scene=S(b("lime_1", 0.35, 0.2, "green", size_attr="small", size=(0.05, 0.05, 0.05)),
          b("lime_2", 0.35, -0.05, "green", size_attr="large", size=(0.07, 0.07, 0.07)),
          b("board_1", 0.65, 0.2, receptacle=True), b("bowl_1", 0.6, -0.25)),
  out=["lime_1", "board_1", "lime_2", "bowl_1"], note="'the other lime' is the one not moved first")

sec(H, "correction", "cocktail-bar")
I("gimme the rye, no, the bourbon", pick(O("bourbon")),
  scene=S(b("rye_1", 0.45, 0.2), b("bourbon_1", 0.45, -0.1), b("gin_1", 0.65, 0.05)),
  out=["bourbon_1"], note="the correction replaces the rye")

sec(H, "coordination", "cocktail-bar")
I("put the jigger and the bar spoon on the bar mat",
  put(O("jigger"), on(O("bar mat"))), put(O("bar spoon"), on(O("bar mat"))),
  scene=S(b("jigger_1", 0.35, 0.2), b("bar-spoon_1", 0.35, -0.1), b("bar-mat_1", 0.65, 0.0, receptacle=True)),
  out=["jigger_1", "bar-mat_1", "bar-spoon_1", "bar-mat_1"], note="two pairs to the one mat")

sec(H, "plural", "cocktail-bar")
I("grab the two coupes", pick(O("coupe", n=2)),
  scene=S(b("coupe_1", 0.45, 0.2), b("coupe_2", 0.45, -0.15), b("highball_1", 0.65, 0.0)),
  out=[["coupe_1", "coupe_2"], "defer"], note="exactly two coupes; one gripper, so the second pick waits")
I("put all the lime wedges in the ramekin", put(O("lime wedge", n="all"), in_(O("ramekin"))),
  scene=S(b("lime-wedge_1", 0.35, 0.25), b("lime-wedge_2", 0.35, 0.05), b("lime-wedge_3", 0.35, -0.15),
          b("ramekin_1", 0.65, 0.0)),
  out=[["lime-wedge_1", "lime-wedge_2", "lime-wedge_3"], "ramekin_1"] * 3,
  note="three wedges, each into the ramekin in turn")

sec(H, "ellipsis", "cocktail-bar")
I("put the lemon on the board and the lime to its left",
  put(O("lemon"), on(O("board"))), put(O("lime"), left(DEST)),
  scene=S(b("lemon_1", 0.35, 0.2), b("lime_1", 0.35, -0.15), b("board_1", 0.65, 0.0, receptacle=True), cam=False),
  out=["lemon_1", "board_1", "lime_1", "board_1"], note="'its left' = left of the board just used (robot frame)")

sec(H, "relation", "cocktail-bar")
I("the bitters bottle to the right of the shaker", pick(O("bitters bottle"), right(O("shaker"))),
  scene=S(b("shaker_1", 0.5, 0.0), b("bitters-bottle_1", 0.5, -0.15), b("bitters-bottle_2", 0.5, 0.15), cam=False),
  out=["bitters-bottle_1"], note="robot frame only: right = -y")

sec(H, "region", "cocktail-bar")
I("put the ice scoop at the back of the bar", put(O("ice scoop"), on(T("back"))),
  scene=S(table(), b("ice-scoop_1", 0.35, 0.1), b("ice-bucket_1", 0.35, -0.25), cam=False),
  out=["ice-scoop_1", "table_1"], note="the bar top is the work surface; its back half in the robot frame")

sec(H, "part", "cocktail-bar")
I("put the lime in the left compartment of the garnish tray",
  put(O("lime"), in_(O("compartment", part="left compartment", of=O("garnish tray")))),
  scene=S(b("garnish-tray_1", 0.6, 0.0, graspable=False),
          b("compartment_left", 0.6, 0.105, cat="compartment", z=0.03, part_of="garnish-tray_1",
            part="left compartment", receptacle=True, graspable=False),
          b("compartment_mid", 0.6, 0.0, cat="compartment", z=0.03, part_of="garnish-tray_1",
            part="middle compartment", receptacle=True, graspable=False),
          b("compartment_right", 0.6, -0.105, cat="compartment", z=0.03, part_of="garnish-tray_1",
            part="right compartment", receptacle=True, graspable=False),
          b("lime_1", 0.35, 0.2), b("lemon_1", 0.35, -0.2)),
  out=["lime_1", "compartment_left"], note="the tray declares three compartments; 'left compartment' is a name")

sec(H, "multiword", "cocktail-bar")
I("pass me the simple syrup", pick(O("simple syrup")),
  scene=S(b("simple-syrup_1", 0.45, 0.2), b("honey-syrup_1", 0.45, -0.1), b("grenadine-bottle_1", 0.65, 0.1)),
  out=["simple-syrup_1"], note="simple and honey syrup are different syrups")
I("grab the hawthorne strainer", pick(O("hawthorne strainer")),
  scene=S(b("hawthorne-strainer_1", 0.45, 0.2), b("julep-strainer_1", 0.45, -0.15), b("strainer_1", 0.65, 0.0)),
  out=["hawthorne-strainer_1"], note="one hawthorne strainer; the other strainers have other names")

sec(H, "attribute", "cocktail-bar")
I("the copper mug", pick(O("mug", m="metal")),
  scene=S(b("mug_1", 0.45, 0.2, material="ceramic"), b("mug_2", 0.45, -0.15, material="metal")),
  out=["mug_2"], note="copper = metal; the other mug is ceramic")

sec(H, "comparative", "cocktail-bar")
I("the shaker tin that's bigger than the mixing glass",
  pick(O("shaker tin"), A("larger_than", O("mixing glass"))),
  scene=S(b("shaker-tin_1", 0.45, 0.25, size=(0.07, 0.07, 0.1)), b("shaker-tin_2", 0.45, -0.05),
          b("mixing-glass_1", 0.65, 0.1)),
  out=["shaker-tin_2"], note="tin_2 (10 x 10 x 18 cm) is bigger than the glass (9 x 9 x 14), tin_1 smaller")

sec(H, "cue-scope", "cocktail-bar")
I("put the lemon on the right board, from where you are",
  put(O("lemon"), on(O("board")), daf=["rightmost"], cue="robot"),
  scene=S(b("lemon_1", 0.35, 0.0), b("board_1", 0.65, 0.25, receptacle=True), b("board_2", 0.65, -0.25,
          receptacle=True)),
  out=["lemon_1", "board_2"], note="the closing cue is the robot's, for the whole put: its right board is board_2")

sec(H, "frame-conflict", "cocktail-bar")
I("the coupe on your left from my point of view", pick(O("coupe"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(b("coupe_1", 0.5, 0.25), b("coupe_2", 0.5, -0.25), user=True),
  out=["defer"], note="'your left' (robot) and 'my point of view' (user) contradict each other")

sec(H, "pronoun", "cocktail-bar")
I("grab the muddler and set it down on the bar mat", put(O("muddler"), on(O("bar mat"))),
  scene=S(b("muddler_1", 0.35, 0.2), b("bar-spoon_1", 0.35, -0.1), b("bar-mat_1", 0.65, 0.0, receptacle=True)),
  out=["muddler_1", "bar-mat_1"], note="'it' = the held muddler")
I("put the one you're holding in the glass", place(HELD, in_(O("glass"))),
  scene=S(b("lime_1", 0.3, 0.0, z=0.3), b("glass_1", 0.6, 0.15), b("coupe_1", 0.6, -0.2), held="lime_1"),
  out=["glass_1"], note="the held lime goes into the one glass")

sec(H, "verb", "cocktail-bar")
I("Toss me the bar towel", pick(O("bar towel")),
  scene=S(b("bar-towel_1", 0.45, 0.15, "white"), b("bar-towel_2", 0.45, -0.15, "black"), b("napkin_1", 0.65, 0.0)),
  out=["defer"], note="toss me X = pick X; two bar towels and no colour said: ambiguous")

sec(H, "verb-unsupported", "cocktail-bar")
I("pour the gin into the mixing glass", err=True,
  scene=S(b("gin_1", 0.45, 0.2), b("mixing-glass_1", 0.45, -0.15)), out=["defer"],
  note="pouring is not a pick or place: an error")
I("shake the tin for ten seconds", err=True,
  scene=S(b("shaker-tin_1", 0.5, 0.0)), out=["defer"], note="shaking is no supported action")

sec(H, "politeness", "cocktail-bar")
I("be a star and pass me the peeler, cheers", pick(O("peeler")),
  scene=S(b("peeler_1", 0.45, 0.1), b("muddler_1", 0.45, -0.2)),
  out=["peeler_1"], note="request frame and thanks consumed")

sec(H, "typo", "cocktail-bar")
I("grab the jiger", pick(O("jigger")),
  scene=S(b("jigger_1", 0.45, 0.1), b("shaker_1", 0.45, -0.2)),
  out=["jigger_1"], note="spelling corrected; one jigger")

sec(H, "unparsed", "cocktail-bar")
I("grab the glass with the salt rim", pick(O("glass"), un=["salt rim"]),
  scene=S(b("glass_1", 0.45, 0.2), b("glass_2", 0.45, -0.2)),
  out=["defer"], note="a rim is no slot: reported, the pick clarifies")
I("the sticky bottle of grenadine", pick(O("grenadine bottle"), un=["sticky"]),
  scene=S(b("grenadine-bottle_1", 0.45, 0.2), b("grenadine-bottle_2", 0.45, -0.2)),
  out=["defer"], note="touch words are reported")

# ================================================================ photo-studio

sec(H, "plain", "photo-studio")
I("hand me the light meter", pick(O("light meter")),
  scene=S(b("light-meter_1", 0.45, 0.15), b("light-meter_2", 0.45, -0.15), b("lens_1", 0.65, 0.1)),
  out=["defer"], note="two identical light meters: ambiguous")
I("put the memory card in the card wallet", put(O("memory card"), in_(O("card wallet"))),
  scene=S(b("memory-card_1", 0.35, 0.2), b("card-wallet_1", 0.6, -0.1, receptacle=True), b("battery_1", 0.35, -0.2)),
  out=["memory-card_1", "card-wallet_1"], note="one card, one wallet it fits")
I("Grab the lens cloth please", pick(O("lens cloth")),
  scene=S(b("lens-cloth_1", 0.5, 0.0), b("lens-cloth_2", 0.4, 0.3), b("lens-cap_1", 0.4, -0.3)),
  out=["defer"], note="two lens cloths, nothing to tell them apart: ambiguous")
I("pop the flash on the tray", put(O("flash"), on(O("tray"))),
  scene=S(b("flash_1", 0.35, 0.2), b("tray_1", 0.65, -0.05), b("light-meter_1", 0.35, -0.25)),
  out=["flash_1", "tray_1"], note="one flash, one tray")

sec(H, "ordinal", "photo-studio")
I("the third candle from camera left", pick(O("candle"), af=[("leftmost", 3)], cue="camera"),
  scene=S(*[b(f"candle_{i + 1}", 0.5, 0.3 - 0.2 * i, "white") for i in range(4)]),
  out=["candle_2"], note="camera left = -y: candle_4, candle_3, then candle_2")

sec(H, "superlative", "photo-studio")
I("the lens closest to the camera body", pick(O("lens"), closest(O("camera body"))),
  scene=S(b("camera-body_1", 0.55, 0.25), b("lens_1", 0.55, 0.14), b("lens_2", 0.4, -0.3)),
  out=["lens_1"], note="lens_1 sits 3 cm from the body, lens_2 far away")

sec(H, "middle", "photo-studio")
I("the middle pear", pick(O("pear"), af=["middle"]),
  scene=S(b("pear_1", 0.3, 0.0), b("pear_2", 0.5, 0.2), b("pear_3", 0.7, -0.1), cam=False),
  out=["defer"], note="the pears spread comparably along both axes: pear_2 is the middle one front to back, pear_1 "
                      "left to right; the axis is latent, so this clarifies")

sec(H, "negation", "photo-studio")
I("the reflector that isn't gold", pick(O("reflector", ex=[X("gold")])),
  scene=S(b("reflector_1", 0.45, 0.25, "gold"), b("reflector_2", 0.45, -0.15, "silver")),
  out=["reflector_2"], note="the gold one is excluded")

sec(H, "exclusion", "photo-studio")
I("any memory card except the blue one", pick(O("memory card", ex=[X("blue")])),
  scene=S(b("memory-card_1", 0.45, 0.15, "blue"), b("memory-card_2", 0.45, -0.15, "black")),
  out=["memory-card_2"], note="two cards, the blue one excluded")

sec(H, "correction", "photo-studio")
I("grab the white reflector, sorry, the silver one", pick(O("reflector", "silver")),
  scene=S(b("reflector_1", 0.45, 0.25, "white"), b("reflector_2", 0.45, -0.15, "silver")),
  out=["reflector_2"], note="the correction replaces white by silver")

sec(H, "coordination", "photo-studio")
I("put the lens cloth and the blower in the camera bag",
  put(O("lens cloth"), in_(O("camera bag"))), put(O("blower"), in_(O("camera bag"))),
  scene=S(b("lens-cloth_1", 0.35, 0.25), b("blower_1", 0.35, -0.05), b("camera-bag_1", 0.65, 0.0,
          receptacle=True)),
  out=["lens-cloth_1", "camera-bag_1", "blower_1", "camera-bag_1"], note="two pairs into the one bag")

sec(H, "plural", "photo-studio")
I("put both batteries on the charger", put(O("battery", n=2), on(O("charger"))),
  scene=S(b("battery_1", 0.35, 0.2), b("battery_2", 0.35, -0.05), b("charger_1", 0.65, 0.0, receptacle=True)),
  out=[["battery_1", "battery_2"], "charger_1", ["battery_1", "battery_2"], "charger_1"],
  note="exactly two batteries, one pair each")

sec(H, "ellipsis", "photo-studio")
I("put the apple on the plate and the pear as well",
  put(O("apple"), on(O("plate"))), put(O("pear"), on(DEST)),
  scene=S(b("apple_1", 0.35, 0.2, "red"), b("pear_1", 0.35, -0.1), b("plate_1", 0.65, 0.0)),
  out=["apple_1", "plate_1", "pear_1", "plate_1"], note="'as well' = the same plate")

sec(H, "relation", "photo-studio")
I("the lemon in front of the vase", pick(O("lemon"), front(O("vase"))),
  scene=S(b("vase_1", 0.6, 0.0), b("lemon_1", 0.42, 0.0), b("lemon_2", 0.6, 0.25), cam=False),
  out=["lemon_1"], note="robot frame only: lemon_1 is straight in front of the vase")
I("the lens cap between the camera body and the flash",
  pick(O("lens cap"), *between(O("camera body"), O("flash"))),
  scene=S(b("camera-body_1", 0.5, 0.25), b("flash_1", 0.5, -0.25), b("lens-cap_1", 0.5, 0.0),
          b("lens-cap_2", 0.3, 0.35)),
  out=["lens-cap_1"], note="lens-cap_1 lies halfway between the two")

sec(H, "region", "photo-studio")
I("put the fruit bowl in the front left corner of the table", put(O("fruit bowl"), on(T("front_left"))),
  scene=S(table(), b("fruit-bowl_1", 0.6, -0.2), b("vase_1", 0.75, 0.3), cam=False),
  out=["fruit-bowl_1", "table_1"], note="the robot's front left quadrant")

sec(H, "part", "photo-studio")
I("put the lens in the left compartment of the camera bag",
  put(O("lens"), in_(O("compartment", part="left compartment", of=O("camera bag")))),
  scene=S(b("camera-bag_1", 0.65, 0.0, graspable=False),
          b("compartment_left", 0.65, 0.07, cat="compartment", size=(0.12, 0.1, 0.15), z=0.1,
            part_of="camera-bag_1", part="left compartment", receptacle=True, graspable=False),
          b("compartment_right", 0.65, -0.07, cat="compartment", size=(0.12, 0.1, 0.15), z=0.1,
            part_of="camera-bag_1", part="right compartment", receptacle=True, graspable=False),
          b("lens_1", 0.35, 0.2), b("camera-body_1", 0.35, -0.2)),
  out=["lens_1", "compartment_left"], note="the bag declares two compartments")

sec(H, "multiword", "photo-studio")
I("grab the lens hood", pick(O("lens hood")),
  scene=S(b("lens-hood_1", 0.45, 0.2), b("lens-cap_1", 0.45, -0.1), b("lens_1", 0.65, 0.05)),
  out=["lens-hood_1"], note="hood, cap and lens are different things")

sec(H, "attribute", "photo-studio")
I("the small tripod", pick(O("tripod", s="small")),
  scene=S(b("tripod_1", 0.4, 0.25, size_attr="small", size=(0.15, 0.05, 0.05)),
          b("tripod_2", 0.55, -0.15, size_attr="large")),
  out=["tripod_1"], note="the detector states both sizes")

sec(H, "comparative", "photo-studio")
I("the vase that's taller than the candle", pick(O("vase"), A("taller_than", O("candle"))),
  scene=S(b("vase_1", 0.45, 0.25, size=(0.1, 0.1, 0.3)), b("vase_2", 0.45, -0.05, size=(0.1, 0.1, 0.1)),
          b("candle_1", 0.65, 0.1)),
  out=["vase_1"], note="the candle is 15 cm; vase_1 30 cm, vase_2 10 cm")

sec(H, "cue-scope", "photo-studio")
I("put the camera-right apple on the riser",
  put(O("apple"), on(O("riser")), af=["rightmost"], cue="camera"),
  scene=S(b("apple_1", 0.4, 0.2, "red"), b("apple_2", 0.4, -0.2, "red"), b("riser_1", 0.7, 0.0, receptacle=True)),
  out=["apple_1", "riser_1"], note="camera right = +y: apple_1; the camera cue holds for the place too")

sec(H, "frame-conflict", "photo-studio")
I("grab the lens on the left from the camera's view, from your point of view",
  pick(O("lens"), af=["leftmost"], conflict=("camera", "robot")),
  scene=S(b("lens_1", 0.5, 0.25), b("lens_2", 0.5, -0.25)),
  out=["defer"], note="two contradictory views named: the frame is asked")

sec(H, "pronoun", "photo-studio")
I("pick up the flash and hand it to me", pick(O("flash")),
  scene=S(b("flash_1", 0.45, 0.15), b("light-meter_1", 0.45, -0.15)),
  out=["flash_1"], note="'hand it to me' after the pick is the handing over")

sec(H, "verb", "photo-studio")
I("Bring the lens cloth over", pick(O("lens cloth")),
  scene=S(b("lens-cloth_1", 0.45, 0.15), b("blower_1", 0.45, -0.15)),
  out=["lens-cloth_1"], note="bring X over = pick X")

sec(H, "verb-unsupported", "photo-studio")
I("turn on the ring light", err=True,
  scene=S(b("ring-light_1", 0.6, 0.0, graspable=False)), out=["defer"], note="switching on is no supported action")

sec(H, "politeness", "photo-studio")
I("would you mind passing me the blower, thanks", pick(O("blower")),
  scene=S(b("blower_1", 0.45, 0.15), b("lens-cloth_1", 0.45, -0.15)),
  out=["blower_1"], note="request frame and thanks consumed")

sec(H, "typo", "photo-studio")
I("grab the relfector", pick(O("reflector")),
  scene=S(b("reflector_1", 0.5, 0.2, "silver"), b("reflector_2", 0.5, -0.2, "gold")),
  out=["defer"], note="spelling corrected; two reflectors and no colour said: ambiguous")

sec(H, "unparsed", "photo-studio")
I("the scratched lens", pick(O("lens"), un=["scratched"]),
  scene=S(b("lens_1", 0.45, 0.2), b("lens_2", 0.45, -0.2)),
  out=["defer"], note="a condition word is reported")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "cocktail-bar")
I("put the coupe on the tray", put(O("coupe"), on(O("tray"))),
  scene=S(b("coupe_1", 0.35, 0.15), b("highball_1", 0.35, -0.15), b("tray_1", 0.7, 0.25), b("tray_2", 0.7, -0.25)),
  out=["coupe_1", "defer"], note="one coupe, but two identical trays: the place is ambiguous")
I("hand me the ice scoop", pick(O("ice scoop")),
  scene=S(b("ice-scoop_1", 0.45, 0.15), b("ice-bucket_1", 0.5, -0.2), b("bar-spoon_1", 0.7, 0.2)),
  out=["ice-scoop_1"], note="the scoop, not the bucket")

sec(H, "plain", "photo-studio")
I("put the light meter in the camera bag", put(O("light meter"), in_(O("camera bag"))),
  scene=S(b("light-meter_1", 0.35, 0.2), b("flash_1", 0.35, -0.15), b("camera-bag_1", 0.65, 0.0, receptacle=True)),
  out=["light-meter_1", "camera-bag_1"], note="one light meter, one bag")
I("grab the camera body", pick(O("camera body")),
  scene=S(b("camera-body_1", 0.45, 0.15, "black"), b("lens_1", 0.45, -0.15), b("lens-cap_1", 0.65, 0.0)),
  out=["camera-body_1"], note="one camera body")
