"""heldout9, part A (author F14, ids 001-099 of each class): the untouched third fresh split
of session 6, written after heldout8 was scored. Parts A-C together cover every class of
data/corpus/README.md plus ``correction``, about a fifth of them plain requests.

Voices new to the corpus, two per file: ``aquarium-shop`` (staff at a fish shop counter: fish
bags, nets, tanks, tubs of fish food, water conditioner, heaters, air stones, castle
ornaments, a supply cabinet) and ``ski-rental`` (a ski-rental desk: helmets, goggles, ski
boots, ski poles, boot bags, wax tins, hand warmers, beanies, lift passes, a boot rack). Part
B: ``dental-clinic``, ``flower-market``; part C: ``print-shop``, ``picnic``.

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions, docs/grounding.md, docs/scene.md and the call format of kit.py / build.py only:
no parser, grounder or bench was run on these items; no parser source, parser test, corpus
jsonl or other items file's sentences or scenes were read. Scene frames as in kit.py: robot
left = +y, front = nearer the robot (small x); the standard external camera stands across the
table (its left = -y, its front = large x). With no cue a directional word is read in every
frame the scene offers, so a scene meant to execute one has no camera (``cam=False``); a scene
with the camera whose frames disagree defers. A human-view cue ("my side") with no posed user
reads in the external camera. Every object that receives a place is a receptacle (set
explicitly here) and fits by docs/grounding.md's rule. A scene with a table region holds
``table_1`` (top at z = 0). Any primitive with an unparsed span defers.

Conventions applied in parts A-C beyond data/corpus/README.md (each consistent with it):

- "ta" / "cheers" / "thanks" / "thank you so much" closing a request are politeness;
  "sorry to be a pain, but", "be an angel and", "would you be a sweetheart and", "if it's
  not too much trouble" are request frames, consumed like the README's.
- Nouns plural in form that name one object stay one object, no count: "goggles",
  "secateurs" (README: scissors, pliers).
- "a tub of fish food" / "a roll of twine" / "a box of business cards" / "a ream of paper"
  name the vessel by its contents (README: "a roll of tape" = tape roll): ``fish food tub``,
  ``twine roll``, ``business card box``, ``paper ream``.
- Trade names stay whole and are not their head's kind: "bone folder" is no folder,
  "watering can" no can, "helmet liner" no helmet, "bud vase" a vase of its own kind,
  "impression tray" / "instrument tray" two kinds of tray.
- "then hand me the other X" after a pick is a second pick: it does not execute (one gripper).
- "the X that's bigger than the Y" = ``larger_than`` Y (README: comparatives).
"""

from build import I, sec
from kit import *

H = "heldout9"
#: Sizes of parts A-C's categories not in kit.SIZES (w = x extent, d = y extent, h; metres).
SZ = {
    # aquarium-shop
    "fish bag": (0.15, 0.12, 0.18), "fish net": (0.25, 0.1, 0.03), "tank": (0.4, 0.25, 0.25),
    "fish food": (0.06, 0.06, 0.09), "fish food tub": (0.08, 0.08, 0.1), "water conditioner": (0.06, 0.06, 0.16),
    "gravel bag": (0.2, 0.12, 0.06), "castle ornament": (0.1, 0.1, 0.12), "heater": (0.25, 0.04, 0.04),
    "air stone": (0.03, 0.03, 0.02), "test kit": (0.15, 0.1, 0.05), "bucket": (0.25, 0.25, 0.25),
    "java fern": (0.08, 0.08, 0.15), "anubias": (0.08, 0.08, 0.12), "sponge filter": (0.08, 0.08, 0.12),
    "siphon": (0.3, 0.05, 0.05), "supply cabinet": (0.3, 0.3, 0.4), "drawer": (0.28, 0.28, 0.1),
    # ski-rental
    "helmet": (0.22, 0.18, 0.15), "goggles": (0.18, 0.08, 0.06), "ski boot": (0.3, 0.12, 0.3),
    "ski pole": (0.9, 0.03, 0.03), "boot bag": (0.4, 0.25, 0.25), "wax tin": (0.08, 0.08, 0.03),
    "ski wax": (0.07, 0.04, 0.03), "scraper": (0.12, 0.06, 0.01), "ski wax scraper": (0.12, 0.06, 0.01),
    "ice scraper": (0.2, 0.1, 0.02), "hand warmer": (0.08, 0.05, 0.01), "beanie": (0.2, 0.15, 0.05),
    "lift pass": (0.085, 0.055, 0.005), "helmet liner": (0.2, 0.16, 0.06), "shelf": (0.5, 0.22, 0.03),
    "rack": (0.5, 0.3, 0.1), "crate": (0.4, 0.3, 0.3), "bin": (0.3, 0.3, 0.3),
}


def ob(oid: str, x: float, y: float, color: str | None = None, **kw) -> dict:
    """A scene object with this split's sizes (the category from the id unless cat=)."""
    cat = kw.pop("cat", None) or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, color, cat=cat, **kw)


def rec(oid: str, x: float, y: float, color: str | None = None, **kw) -> dict:
    """A destination: a receptacle whatever its label."""
    return ob(oid, x, y, color, receptacle=True, **kw)


def inside(oid: str, cont: dict, color: str | None = None, dx: float = 0.0, dy: float = 0.0, **kw) -> dict:
    """An object resting inside ``cont``: its centre over the container, its bottom 5 mm
    above the container's bottom."""
    d = ob(oid, cont["position"][0] + dx, cont["position"][1] + dy, color, **kw)
    bottom = cont["position"][2] - cont["size"][2] / 2 + 0.005
    d["position"][2] = round(bottom + d["size"][2] / 2, 4)
    return d


def ontop(oid: str, sup: dict, color: str | None = None, dx: float = 0.0, dy: float = 0.0, **kw) -> dict:
    """An object standing on ``sup``'s top face."""
    d = ob(oid, sup["position"][0] + dx, sup["position"][1] + dy, color, **kw)
    d["position"][2] = round(sup["position"][2] + sup["size"][2] / 2 + d["size"][2] / 2, 4)
    return d


def table() -> dict:
    """The work surface (top at z = 0) for region phrases."""
    return o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01)


def held(oid: str, **kw) -> dict:
    """The object in the gripper, above the table."""
    d = ob(oid, 0.3, 0.0, **kw)
    d["position"][2] = 0.35
    return d


# ============================================================================ aquarium-shop

sec(H, "plain", "aquarium-shop")
I("Pop the water conditioner in the bucket, would you?",
  put(O("water conditioner"), in_(O("bucket"))),
  scene=S(ob("water-conditioner_1", 0.4, 0.2), ob("fish-food_1", 0.4, -0.1), ob("fish-food_2", 0.4, -0.3),
          rec("bucket_1", 0.68, 0.1)),
  out=["water-conditioner_1", "bucket_1"],
  note="one water conditioner, one bucket: the two fish food tubs are no rivals; 'pop X in Y' = put")
I("could you put the fish net on the tray please",
  put(O("fish net"), on(O("tray"))),
  scene=S(ob("fish-net_1", 0.35, 0.2, "green"), ob("siphon_1", 0.35, -0.2), rec("tray_1", 0.65, 0.0)),
  out=["fish-net_1", "tray_1"],
  note="one fish net and one tray; the siphon is no net")
I("Mate, can you bring me the java fern",
  pick(O("java fern")),
  scene=S(ob("java-fern_1", 0.45, 0.25), ob("java-fern_2", 0.45, -0.05), ob("anubias_1", 0.6, -0.3)),
  out=["defer"],
  note="two java ferns that look alike and nothing said tells them apart: ask, never pick one")
I("Stick the heater in the tank, ta.",
  put(O("heater"), in_(O("tank"))),
  scene=S(ob("heater_1", 0.35, 0.25), ob("air-stone_1", 0.35, -0.05), ob("air-stone_2", 0.35, -0.15),
          rec("tank_1", 0.65, -0.15)),
  out=["heater_1", "tank_1"],
  note="one heater, one tank ('ta' = thanks); the heater's 4 cm side fits the tank")

sec(H, "attribute", "aquarium-shop")
I("can you grab me the blue tub of fish food",
  pick(O("fish food tub", "blue")),
  scene=S(ob("fish-food-tub_1", 0.45, 0.2, "blue"), ob("fish-food-tub_2", 0.45, -0.2, "red")),
  out=["fish-food-tub_1"],
  note="two fish food tubs, blue and red: the blue one; 'a tub of fish food' = fish food tub")

sec(H, "ordinal", "aquarium-shop")
I("Grab the third fish bag from the left, please.",
  pick(O("fish bag"), af=[("leftmost", 3)]),
  scene=S(*[ob(f"fish-bag_{i + 1}", 0.5, round(0.3 - 0.2 * i, 3)) for i in range(4)], cam=False),
  out=["fish-bag_3"],
  note="four fish bags in a row, robot frame only (no camera): from the robot's left the third is fish-bag_3")
I("Second fish net from the right.",
  pick(O("fish net"), af=[("rightmost", 2)]),
  scene=S(*[ob(f"fish-net_{i + 1}", 0.5, round(0.3 - 0.2 * i, 3)) for i in range(4)]),
  out=["defer"],
  note="four nets in a row and the external camera across the table: second from the robot's right is "
       "fish-net_3, second from the camera's right is fish-net_2; no cue says which: frames disagree, defer")

sec(H, "superlative", "aquarium-shop")
I("Stick the biggest castle ornament in the tank.",
  put(O("castle ornament"), in_(O("tank")), af=["largest"]),
  scene=S(ob("castle-ornament_1", 0.38, 0.25, size=(0.07, 0.07, 0.08)),
          ob("castle-ornament_2", 0.38, 0.05, size=(0.1, 0.1, 0.12)),
          ob("castle-ornament_3", 0.38, -0.17, size=(0.14, 0.14, 0.16)), rec("tank_1", 0.7, 0.0)),
  out=["castle-ornament_3", "tank_1"],
  note="three castle ornaments of clearly different sizes: the largest (14 cm) fits the 25 cm tank")
I("Grab me the fish net that's closest to the tank, cheers.",
  pick(O("fish net"), closest(O("tank"))),
  scene=S(ob("fish-net_1", 0.45, 0.05), ob("fish-net_2", 0.4, -0.3), ob("tank_1", 0.65, 0.3)),
  out=["fish-net_1"],
  note="fish-net_1 is about 0.3 m from the tank, fish-net_2 about 0.6 m: the closer one")

sec(H, "middle", "aquarium-shop")
I("Pass me the middle heater.",
  pick(O("heater"), af=["middle"]),
  scene=S(ob("heater_1", 0.5, 0.25), ob("heater_2", 0.5, 0.0), ob("heater_3", 0.5, -0.25)),
  out=["heater_2"],
  note="three heaters in a row along y: the middle one is the same in every frame")

sec(H, "negation", "aquarium-shop")
I("Take the gravel bag, not the black one.",
  pick(O("gravel bag", ex=[X("black")])),
  scene=S(ob("gravel-bag_1", 0.45, 0.2, "black"), ob("gravel-bag_2", 0.45, -0.15, "white")),
  out=["gravel-bag_2"],
  note="two gravel bags, black and white: not the black one leaves the white one")

sec(H, "exclusion", "aquarium-shop")
I("Every air stone except the blue one onto the tray.",
  put(O("air stone", n="all", ex=[X("blue")]), on(O("tray"))),
  scene=S(ob("air-stone_1", 0.35, 0.25, "gray"), ob("air-stone_2", 0.35, 0.1, "gray"),
          ob("air-stone_3", 0.35, -0.05, "blue"), rec("tray_1", 0.65, -0.1)),
  out=[["air-stone_1", "air-stone_2"], "tray_1", ["air-stone_1", "air-stone_2"], "tray_1"],
  note="three air stones, one blue: every one but the blue goes on the tray, one pick/place pair each")

sec(H, "other", "aquarium-shop")
I("Put the red fish bag in the tank and the other fish bag in the bucket.",
  put(O("fish bag", "red"), in_(O("tank"))), put(O("fish bag", other=True), in_(O("bucket"))),
  scene=S(ob("fish-bag_1", 0.35, 0.25, "red"), ob("fish-bag_2", 0.35, -0.05, "green"),
          rec("tank_1", 0.7, 0.2), rec("bucket_1", 0.7, -0.25)),
  out=["fish-bag_1", "tank_1", "fish-bag_2", "bucket_1"],
  note="two fish bags: the red one to the tank, then the other (green) one to the bucket")

sec(H, "correction", "aquarium-shop")
I("Hand me the blue test kit, no sorry, the yellow one.",
  pick(O("test kit", "yellow")),
  scene=S(ob("test-kit_1", 0.45, 0.2, "blue"), ob("test-kit_2", 0.45, -0.15, "yellow")),
  out=["test-kit_2"],
  note="the speaker corrects blue to yellow: the yellow test kit")

sec(H, "coordination", "aquarium-shop")
I("Pop the siphon and the sponge filter in the blue bucket.",
  put(O("siphon"), in_(O("bucket", "blue"))), put(O("sponge filter"), in_(O("bucket", "blue"))),
  scene=S(ob("siphon_1", 0.35, 0.25), ob("sponge-filter_1", 0.35, -0.05), rec("bucket_1", 0.7, 0.22, "blue"),
          rec("bucket_2", 0.7, -0.2, "white")),
  out=["siphon_1", "bucket_1", "sponge-filter_1", "bucket_1"],
  note="both go into the blue bucket; the white bucket is no destination")

sec(H, "relation", "aquarium-shop")
I("grab the fish food next to the heater",
  pick(O("fish food"), nxt(O("heater"))),
  scene=S(ob("heater_1", 0.45, 0.0), ob("fish-food_1", 0.45, 0.075), ob("fish-food_2", 0.45, -0.3)),
  out=["fish-food_1"],
  note="fish-food_1 stands 2 cm beside the heater, fish-food_2 25 cm away")

sec(H, "unparsed", "aquarium-shop")
I("Can you grab the fish bag with the angelfish in it?",
  pick(O("fish bag"), un=["angelfish in it"]),
  scene=S(ob("fish-bag_1", 0.45, 0.2), ob("fish-bag_2", 0.45, -0.15)),
  out=["defer"],
  note="what swims in a bag is contents the program cannot carry: reported, the pick defers")

I("the fish bag thats leaking a bit, can you grab that one",
  pick(O("fish bag"), un=["leaking a bit"]),
  scene=S(ob("fish-bag_1", 0.45, 0.2), ob("fish-bag_2", 0.45, -0.15)),
  out=["defer"],
  note="a leak is a condition with no attribute key: reported, the pick defers")

sec(H, "typo", "aquarium-shop")
I("put the heatr in the tank pls",
  put(O("heater"), in_(O("tank"))),
  scene=S(ob("heater_1", 0.35, 0.2), ob("air-stone_1", 0.35, -0.2), rec("tank_1", 0.68, 0.0)),
  out=["heater_1", "tank_1"],
  note="'heatr' = heater (a typo); one heater, one tank")

sec(H, "cue-scope", "aquarium-shop")
I("From my side: the fish food on the left goes in the bucket on the right.",
  put(O("fish food"), in_(O("bucket")), af=["leftmost"], daf=["rightmost"], cue="user"),
  scene=S(ob("fish-food_1", 0.4, 0.2), ob("fish-food_2", 0.4, -0.2), rec("bucket_1", 0.7, 0.25),
          rec("bucket_2", 0.7, -0.25)),
  out=["fish-food_2", "bucket_1"],
  note="the sentence cue (my side) holds for both steps; no user pose, so it reads in the external camera "
       "across the table: its left is the robot's right (fish-food_2), its right the robot's left (bucket_1)")

sec(H, "frame-conflict", "aquarium-shop")
I("Pick up the castle ornament on my left, from the robot's view.",
  pick(O("castle ornament"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(ob("castle-ornament_1", 0.45, 0.22), ob("castle-ornament_2", 0.45, -0.18)),
  out=["defer"],
  note="'my left' and 'the robot's view' name two frames that disagree here: clarify the view")

sec(H, "part", "aquarium-shop")
_cab = ob("supply-cabinet_1", 0.65, 0.2, graspable=False)
_dtop = ob("drawer_top", 0.65, 0.2, cat="drawer", z=0.33, part_of="supply-cabinet_1", part="top drawer",
           graspable=False, receptacle=True)
_dbot = ob("drawer_bottom", 0.65, 0.2, cat="drawer", z=0.1, part_of="supply-cabinet_1", part="bottom drawer",
           graspable=False, receptacle=True)
I("Get the fish net out of the top drawer of the supply cabinet.",
  pick(O("fish net"), in_(O("drawer", part="top drawer", of=O("supply cabinet")))),
  scene=S(_cab, _dtop, _dbot, inside("fish-net_1", _dtop), ob("fish-net_2", 0.35, -0.2)),
  out=["fish-net_1"],
  note="two nets: one lies in the cabinet's top drawer (a declared part), the other on the table")

sec(H, "verb-unsupported", "aquarium-shop")
I("Scrub the algae off the tank glass.", err=True,
  note="scrubbing is no pick or place: an error")

# ============================================================================ ski-rental

sec(H, "plain", "ski-rental")
I("Put the red helmet on the shelf.",
  put(O("helmet", "red"), on(O("shelf"))),
  scene=S(ob("helmet_1", 0.35, 0.25, "red"), ob("helmet_2", 0.35, -0.05, "blue"), rec("shelf_1", 0.68, -0.1)),
  out=["helmet_1", "shelf_1"],
  note="two helmets, red and blue: the red one onto the one shelf")
I("Grab the goggles for me, cheers.",
  pick(O("goggles")),
  scene=S(ob("goggles_1", 0.45, 0.2), ob("goggles_2", 0.45, -0.15)),
  out=["defer"],
  note="'goggles' is one object (no count), but two identical pairs lie there: ask which")
I("Stick the black ski pole in the bin.",
  put(O("ski pole", "black"), in_(O("bin"))),
  scene=S(ob("ski-pole_1", 0.55, 0.3, "black"), ob("ski-pole_2", 0.55, 0.15, "silver"), rec("bin_1", 0.5, -0.3)),
  out=["ski-pole_1", "bin_1"],
  note="two poles, black and silver: the black one; its 3 cm side fits the bin")
I("Put the boot bag in the crate, please.",
  put(O("boot bag"), in_(O("crate"))),
  scene=S(ob("boot-bag_1", 0.35, 0.25), ob("helmet_1", 0.35, -0.1), rec("crate_1", 0.75, -0.05)),
  out=["boot-bag_1", "crate_1"],
  note="one boot bag, one crate; the bag's 25 cm side fits the crate's 30 cm")

sec(H, "plural", "ski-rental")
I("Put all the hand warmers in the basket.",
  put(O("hand warmer", n="all"), in_(O("basket"))),
  scene=S(ob("hand-warmer_1", 0.35, 0.3), ob("hand-warmer_2", 0.35, 0.15), ob("hand-warmer_3", 0.35, 0.0),
          rec("basket_1", 0.65, -0.2)),
  out=[["hand-warmer_1", "hand-warmer_2", "hand-warmer_3"], "basket_1"] * 3,
  note="all three hand warmers into the basket, one pick/place pair each")
I("grab both beanies",
  pick(O("beanie", n=2)),
  scene=S(ob("beanie_1", 0.45, 0.2), ob("beanie_2", 0.45, -0.15)),
  out=[["beanie_1", "beanie_2"], "defer"],
  note="both beanies are exactly the two there; with no place the second pick waits (one gripper)")

sec(H, "ellipsis", "ski-rental")
I("Put the wax tin on the tray and the scraper too.",
  put(O("wax tin"), on(O("tray"))), put(O("scraper"), on(DEST)),
  scene=S(ob("wax-tin_1", 0.35, 0.25), ob("scraper_1", 0.35, 0.05), rec("tray_1", 0.68, -0.1),
          rec("bin_1", 0.4, -0.3)),
  out=["wax-tin_1", "tray_1", "scraper_1", "tray_1"],
  note="'the scraper too' goes where the wax tin went: the same tray")
I("Put the blue helmet in the bin and the goggles next to it.",
  put(O("helmet", "blue"), in_(O("bin"))), put(O("goggles"), nxt(DEST)),
  scene=S(ob("helmet_1", 0.35, 0.25, "blue"), ob("helmet_2", 0.35, 0.0, "white"), ob("goggles_1", 0.35, -0.25),
          rec("bin_1", 0.7, 0.1)),
  out=["helmet_1", "bin_1", "goggles_1", "bin_1"],
  note="blue helmet into the bin, then the one pair of goggles beside that bin")

sec(H, "region", "ski-rental")
I("Could you grab the helmet from the left side of the counter?",
  pick(O("helmet"), on(T("left"))),
  scene=S(table(), ob("helmet_1", 0.5, 0.3), ob("helmet_2", 0.5, -0.3), cam=False),
  out=["helmet_1"],
  note="the counter is the work surface (a table region); robot frame only: its left half is +y, where "
       "helmet_1 is")
I("Put the ski wax in the middle of the table.",
  put(O("ski wax"), on(T("center"))),
  scene=S(table(), ob("ski-wax_1", 0.3, 0.35), ob("wax-tin_1", 0.3, -0.35)),
  out=["ski-wax_1", "table_1"],
  note="one ski wax; the table centre is frame-free")

sec(H, "comparative", "ski-rental")
I("Okay, give me the bigger of the two helmets.",
  pick(O("helmet"), af=["largest"]),
  scene=S(ob("helmet_1", 0.45, 0.2, size=(0.19, 0.16, 0.13)), ob("helmet_2", 0.45, -0.15, size=(0.27, 0.23, 0.19))),
  out=["helmet_2"],
  note="helmet_2 is clearly the larger of the two")
I("Fetch the boot bag that's bigger than the crate.",
  pick(O("boot bag"), A("larger_than", O("crate"))),
  scene=S(ob("boot-bag_1", 0.35, 0.25, size=(0.55, 0.35, 0.35)), ob("boot-bag_2", 0.4, -0.15, size=(0.22, 0.14, 0.14)),
          ob("crate_1", 0.8, -0.1, size=(0.3, 0.2, 0.2))),
  out=["boot-bag_1"],
  note="only boot-bag_1 is bigger than the crate; boot-bag_2 is much smaller")

sec(H, "pronoun", "ski-rental")
I("Pick up the yellow beanie and drop it in the basket.",
  put(O("beanie", "yellow"), in_(O("basket"))),
  scene=S(ob("beanie_1", 0.35, 0.25, "yellow"), ob("beanie_2", 0.35, 0.0, "gray"), rec("basket_1", 0.68, -0.15)),
  out=["beanie_1", "basket_1"],
  note="'it' is the yellow beanie just picked")
I("Put it in the boot bag.",
  place(HELD, in_(O("boot bag"))),
  scene=S(held("goggles_1"), ob("helmet_1", 0.4, 0.25), ob("helmet_2", 0.4, -0.05), rec("boot-bag_1", 0.72, -0.25),
          held="goggles_1"),
  out=["boot-bag_1"],
  note="'it' is the held goggles; one boot bag to put them in")

sec(H, "verb", "ski-rental")
I("Chuck the lift pass in the basket for me, mate.",
  put(O("lift pass"), in_(O("basket"))),
  scene=S(ob("lift-pass_1", 0.35, 0.2), ob("beanie_1", 0.35, -0.15), rec("basket_1", 0.68, 0.0)),
  out=["lift-pass_1", "basket_1"],
  note="'chuck X in Y' = put X in Y")
_rack = rec("rack_1", 0.6, 0.15, cat="rack")
I("Lift the ski boot off the rack.",
  pick(O("ski boot"), on(O("rack"))),
  scene=S(_rack, ontop("ski-boot_1", _rack), ob("ski-boot_2", 0.4, -0.25)),
  out=["ski-boot_1"],
  note="'off the rack' = on the rack (a support); ski-boot_1 stands on it, ski-boot_2 on the table")

sec(H, "politeness", "ski-rental")
I("Sorry to be a pain, but would you mind grabbing the purple goggles?",
  pick(O("goggles", "purple")),
  scene=S(ob("goggles_1", 0.45, 0.2, "purple"), ob("goggles_2", 0.45, -0.15, "black")),
  out=["goggles_1"],
  note="a request frame around a pick: the purple pair")

sec(H, "multiword", "ski-rental")
I("Pass me the ski wax scraper.",
  pick(O("ski wax scraper")),
  scene=S(ob("ski-wax-scraper_1", 0.45, 0.2), ob("ice-scraper_1", 0.45, -0.15)),
  out=["ski-wax-scraper_1"],
  note="the ski wax scraper by its whole name; the ice scraper is another kind of scraper")
_bin = rec("bin_1", 0.6, 0.2)
I("Can you get the helmet liner out of the bin?",
  pick(O("helmet liner"), in_(O("bin"))),
  scene=S(_bin, inside("helmet-liner_1", _bin), ob("helmet_1", 0.4, -0.2), ob("helmet_2", 0.75, -0.25)),
  out=["helmet-liner_1"],
  note="a helmet liner is not a helmet: the one in the bin")

sec(H, "negation", "ski-rental")
_basket = rec("basket_1", 0.6, 0.2)
I("Grab the hand warmer that isn't in the basket.",
  pick(O("hand warmer"), in_(O("basket"), neg=True)),
  scene=S(_basket, inside("hand-warmer_1", _basket), ob("hand-warmer_2", 0.4, -0.2)),
  out=["hand-warmer_2"],
  note="one hand warmer lies in the basket, the other on the table: the one not in it")

I("Not the scratched helmet, the other one.",
  pick(O("helmet"), un=["scratched"]),
  scene=S(ob("helmet_1", 0.45, 0.2), ob("helmet_2", 0.45, -0.15)),
  out=["defer"],
  note="the negated helmet is told apart only by a condition word the program cannot carry: reported "
       "(the contrast word adds no other flag), so the pick defers")

sec(H, "middle", "ski-rental")
I("The goggles in the middle, please.",
  pick(O("goggles"), af=["middle"]),
  scene=S(ob("goggles_1", 0.5, 0.25), ob("goggles_2", 0.5, 0.0), ob("goggles_3", 0.5, -0.25)),
  out=["goggles_2"],
  note="three pairs of goggles in a row: the middle one, the same in every frame")

sec(H, "verb-unsupported", "ski-rental")
I("Put the helmet on the shelf and then wipe the goggles.",
  put(O("helmet"), on(O("shelf"))), top=["wipe the goggles"],
  scene=S(ob("helmet_1", 0.35, 0.2), ob("goggles_1", 0.35, -0.15), rec("shelf_1", 0.68, 0.0)),
  out=["helmet_1", "shelf_1"],
  note="wiping is unsupported; it comes after the put and does not depend on it: the put executes")
I("could you tighten the buckles on the red ski boot", err=True,
  note="tightening buckles is no pick or place: an error")
