"""heldout10, part A (author F16, ids 001-099 of each class): the untouched fourth fresh split
of session 6. Parts A-C together cover every class of data/corpus/README.md plus
``correction``, about a fifth of them plain requests.

Voices new to the corpus, two per file: ``hair-salon`` (stylists and clients at a salon
station: combs, brushes, clips, a hair dryer, spray bottles, tint bowls, rollers, a trolley)
and ``farm-stand`` (a farmer and customers at a roadside stand: punnets, crates, egg cartons,
honey jars, a scale, squash, melons). Part B: ``chemistry-class``, ``woodshop``; part C:
``tea-shop``, ``post-office``.

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions, docs/scene.md / docs/grounding.md and the call format of kit.py / build.py only:
no parser, grounder or bench was run on these items; no parser source, parser test, corpus
jsonl or other items file's sentences or scenes were read. Scene frames as in kit.py: robot
left = +y, front = nearer the robot (small x); the standard external camera stands across the
table (its left = -y, its front = large x). With no cue, a directional word is read in every
frame the scene offers, so a scene meant to execute one has no camera (``sc(..., cam=False)``,
the default here); a scene with the camera whose frames disagree defers. A human-view cue ("my
left") with no posed user reads in the external camera. Every object that receives a place is
marked a receptacle and fits by docs/grounding.md's rule. A scene with a table region holds
``table_1`` (top at z = 0). Any primitive with an unparsed span defers.

Conventions applied in parts A-C beyond data/corpus/README.md (each consistent with it):

- Trade names stay whole as said: "tail comb", "tint bowl", "hair dryer", "egg carton",
  "honey jar" ("a jar of honey" = ``honey jar``, README: a vessel named by its contents),
  "test tube", "wash bottle", "block plane", "tea tin", "parcel scale".
- "the bigger / smaller one" with no "than" and no "of the two" = the size superlative
  (README); "X heavier than Y" / "the heaviest" = weight, reported.
- A customer's "the one I picked out" / "the one you weighed" is what was said or done
  earlier: reported from its first content word (README, heldout5).
- "on the scale" / "on the trolley" / "on the counter mat" as destinations are supports (``on``).
"""

from build import I, sec
from kit import *

H = "heldout10"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "comb": (0.18, 0.04, 0.01), "tail comb": (0.2, 0.03, 0.01), "brush": (0.22, 0.06, 0.05),
    "hair dryer": (0.22, 0.09, 0.2), "spray bottle": (0.08, 0.08, 0.24), "clip": (0.08, 0.03, 0.03),
    "curling iron": (0.3, 0.04, 0.04), "towel": (0.2, 0.2, 0.05), "tint bowl": (0.14, 0.14, 0.06),
    "shampoo bottle": (0.07, 0.07, 0.2), "roller": (0.1, 0.05, 0.05), "trolley": (0.45, 0.35, 0.06),
    "cape": (0.25, 0.2, 0.04), "pomade jar": (0.07, 0.07, 0.05), "hairbrush": (0.22, 0.06, 0.05),
    "egg carton": (0.3, 0.1, 0.07), "honey jar": (0.08, 0.08, 0.11), "crate": (0.4, 0.3, 0.15),
    "scale": (0.25, 0.25, 0.06), "zucchini": (0.2, 0.05, 0.05), "pumpkin": (0.25, 0.25, 0.2),
    "melon": (0.18, 0.18, 0.15), "punnet": (0.12, 0.12, 0.07), "cash box": (0.25, 0.18, 0.1),
    "bag": (0.2, 0.12, 0.25), "squash": (0.15, 0.12, 0.12), "jam jar": (0.07, 0.07, 0.1),
    "onion": (0.07, 0.07, 0.07), "cucumber": (0.2, 0.05, 0.05), "plum": (0.05, 0.05, 0.05),
}


def ob(oid: str, x: float, y: float, color: str | None = None, *, cat: str | None = None, rec: bool = False,
       **kw) -> dict:
    """One object; size from SZ / kit.SIZES by category; ``rec`` marks a receptacle."""
    category = cat or oid.rsplit("_", 1)[0].replace("-", " ")
    size = kw.pop("size", None) or SZ.get(category) or SIZES.get(category, DEFAULT_SIZE)
    if rec:
        kw["receptacle"] = True
    return o(oid, x, y, color, cat=category, size=size, **kw)


def table() -> dict:
    """The work surface for region phrases (top at z = 0)."""
    return o("table_1", 0.5, 0.0, cat="table", size=(1.0, 1.2, 0.02), z=-0.01)


def sc(*objects: dict, cam: bool = False, user: bool = False, held: str | None = None) -> dict:
    """A scene; no camera unless asked (a directional word then has one frame, the robot's)."""
    return S(*objects, cam=cam, user=user, held=held)


# ============================================================ hair-salon
SRC = "hair-salon"

sec(H, "plain", SRC)
I("hand me the tail comb would you",
  pick(O("tail comb")),
  scene=sc(ob("tail-comb_1", 0.4, 0.2), ob("comb_1", 0.4, -0.1), ob("hair-dryer_1", 0.6, 0.0)),
  out=["tail-comb_1"], note="the only tail comb; the plain comb is another kind")
I("pop the shampoo bottle on the trolley for me hun",
  put(O("shampoo bottle"), on(O("trolley"))),
  scene=sc(ob("shampoo-bottle_1", 0.4, 0.25), ob("spray-bottle_1", 0.4, -0.05), ob("trolley_1", 0.6, -0.25, rec=True)),
  out=["shampoo-bottle_1", "trolley_1"], note="one shampoo bottle, one trolley; the spray bottle is another kind")
I("Grab me the hair dryer.",
  pick(O("hair dryer")),
  scene=sc(ob("hair-dryer_1", 0.5, 0.1, "black"), ob("curling-iron_1", 0.4, -0.2), ob("brush_1", 0.6, -0.15)),
  out=["hair-dryer_1"], note="the only hair dryer")
I("could you put the roller in the tint bowl",
  put(O("roller"), in_(O("tint bowl"))),
  scene=sc(ob("roller_1", 0.4, 0.2, "pink"), ob("tint-bowl_1", 0.5, -0.2, "black", rec=True),
           ob("clip_1", 0.65, 0.1)),
  out=["roller_1", "tint-bowl_1"],
  note="the only roller into the only tint bowl (0.05 <= 0.95 x 0.14)")

sec(H, "ordinal", SRC)
I("the second clip from the left, the tortoiseshell looking one",
  pick(O("clip"), af=[("leftmost", 2)], un=["tortoiseshell looking"]),
  scene=sc(*row("clip", 4, x=0.5, y0=0.3, dy=-0.18)),
  out=["defer"], note="'tortoiseshell looking' is a pattern word with no attribute key: reported, the pick defers")
I("gimme the third roller from your right",
  pick(O("roller"), af=[("rightmost", 3)], cue="robot"),
  scene=sc(*row("roller", 4, x=0.5, y0=0.3, dy=-0.18), cam=True),
  out=["roller_2"], note="robot cue: rightmost is roller_4 (smallest y), third from the right is roller_2")

sec(H, "superlative", SRC)
I("erm, the biggest brush, yeah the biggest",
  pick(O("brush"), af=["largest"]),
  scene=sc(ob("brush_1", 0.4, 0.2, size=(0.15, 0.04, 0.04)), ob("brush_2", 0.5, -0.1, size=(0.26, 0.1, 0.05)),
           ob("brush_3", 0.65, 0.15, size=(0.18, 0.05, 0.04))),
  out=["brush_2"], note="brush_2 is clearly the largest; the repeat adds nothing")
I("the spray bottle closest to the sink, the one with water in",
  pick(O("spray bottle"), closest(O("sink")), un=["water in"]),
  scene=sc(ob("spray-bottle_1", 0.4, 0.3), ob("spray-bottle_2", 0.45, -0.15), ob("sink_1", 0.65, 0.35, rec=True,
           size=(0.3, 0.3, 0.15))),
  out=["defer"], note="contents ('water in') have no slot: reported, the pick defers")

sec(H, "middle", SRC)
I("the middle comb of those three",
  pick(O("comb"), af=["middle"]),
  scene=sc(*row("comb", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["comb_2"], note="three combs in a row along y; comb_2 is the middle one ('of those three' adds no count)")

sec(H, "negation", SRC)
I("can I have a cape, not the black one",
  pick(O("cape", ex=[X("black")])),
  scene=sc(ob("cape_1", 0.4, 0.2, "black"), ob("cape_2", 0.55, -0.15, "purple")),
  out=["cape_2"], note="the black cape excluded: cape_2")
I("bring me the clip that isn't on the towel",
  pick(O("clip"), on(O("towel"), neg=True)),
  scene=sc(ob("towel_1", 0.45, 0.2, "white"), ob("clip_1", 0.45, 0.2, z=0.065),
           ob("clip_2", 0.55, -0.2)),
  out=["clip_2"], note="clip_1 rests on the towel; clip_2 is on the counter")

sec(H, "exclusion", SRC)
I("any of the brushes except the pink one",
  pick(O("brush", ex=[X("pink")])),
  scene=sc(ob("brush_1", 0.4, 0.2, "pink"), ob("brush_2", 0.55, -0.15, "black")),
  out=["brush_2"], note="'any of the brushes' is one brush; the pink one excluded leaves brush_2")

sec(H, "attribute", SRC)
I("the purple tint bowl please, the one that's purple not black",
  pick(O("tint bowl", "purple", ex=[X("black")])),
  scene=sc(ob("tint-bowl_1", 0.4, 0.2, "black"), ob("tint-bowl_2", 0.55, -0.15, "purple")),
  out=["tint-bowl_2"], note="purple, and not black: tint-bowl_2")

sec(H, "coordination", SRC)
I("chuck the comb and the tail comb in the drawer",
  put(O("comb"), in_(O("drawer"))), put(O("tail comb"), in_(O("drawer"))),
  scene=sc(ob("comb_1", 0.4, 0.25), ob("tail-comb_1", 0.4, -0.05), ob("drawer_1", 0.65, -0.2, rec=True)),
  out=["comb_1", "drawer_1", "tail-comb_1", "drawer_1"], note="two puts into the one drawer; each comb kind is unique")

sec(H, "plural", SRC)
I("put both curling irons on the trolley",
  put(O("curling iron", n=2), on(O("trolley"))),
  scene=sc(ob("curling-iron_1", 0.25, 0.2), ob("curling-iron_2", 0.25, -0.15), ob("trolley_1", 0.65, 0.0, rec=True)),
  out=[["curling-iron_1", "curling-iron_2"], "trolley_1"] * 2, note="exactly two curling irons, each onto the trolley")

sec(H, "pronoun", SRC)
I("you've got the hairbrush now, stick it in the drawer",
  place(HELD, in_(O("drawer"))),
  scene=sc(ob("hairbrush_1", 0.4, 0.1), ob("drawer_1", 0.6, -0.2, rec=True), held="hairbrush_1"),
  out=["drawer_1"], note="the robot holds the hairbrush: only the place")

sec(H, "verb", SRC)
I("stash the clips in the little jar",
  put(O("clip", n="all"), in_(O("jar", "small"))),
  scene=sc(ob("clip_1", 0.35, 0.25), ob("clip_2", 0.35, 0.05), ob("jar_1", 0.6, -0.2, size_attr="small",
           rec=True, size=(0.08, 0.08, 0.1)), ob("jar_2", 0.6, 0.2, size_attr="large", rec=True, size=(0.12, 0.12, 0.16))),
  out=[["clip_1", "clip_2"], "jar_1", ["clip_1", "clip_2"], "jar_1"],
  note="bare plural clips (both) into the small jar (the detector says small)")

sec(H, "verb-unsupported", SRC)
I("plug the hair dryer in for me",
  err=True,
  scene=sc(ob("hair-dryer_1", 0.5, 0.0)), out=["defer"], note="plugging in is no pick or place: an error")

sec(H, "politeness", SRC)
I("oh you're a lifesaver, could you just pass me the pomade jar, ta",
  pick(O("pomade jar")),
  scene=sc(ob("pomade-jar_1", 0.45, 0.2), ob("jar_1", 0.55, -0.15)),
  out=["pomade-jar_1"], note="politeness and 'ta' consumed; the pomade jar is unique")

sec(H, "typo", SRC)
I("can u grab teh hairdryer on the left",
  pick(O("hairdryer"), af=["leftmost"]),
  scene=sc(ob("hair-dryer_1", 0.5, 0.25, cat="hairdryer"), ob("hair-dryer_2", 0.5, -0.2, cat="hairdryer")),
  out=["hair-dryer_1"], note="'teh' = the; two hairdryers, the robot's left one (larger y)")

sec(H, "unparsed", SRC)
I("the brush with hair stuck in it, chuck it in the bin",
  put(O("brush"), in_(O("bin")), un=["hair stuck in it"]),
  scene=sc(ob("brush_1", 0.4, 0.2), ob("brush_2", 0.55, -0.15), ob("bin_1", 0.7, 0.3, rec=True, size=(0.25, 0.25, 0.3))),
  out=["defer"], note="the condition 'hair stuck in it' has no slot: reported on the pick, which defers")

sec(H, "correction", SRC)
I("the red clip - no, the yellow one, put it on the cape",
  put(O("clip", "yellow"), on(O("cape"))),
  scene=sc(ob("clip_1", 0.35, 0.2, "red"), ob("clip_2", 0.35, -0.1, "yellow"),
           ob("cape_1", 0.65, 0.0, rec=True)),
  out=["clip_2", "cape_1"], note="the red clip retracted; the yellow one onto the cape")

sec(H, "relation", SRC)
I("the comb next to the spray bottle",
  pick(O("comb"), nxt(O("spray bottle"))),
  scene=sc(ob("comb_1", 0.45, 0.3), ob("spray-bottle_1", 0.45, 0.18), ob("comb_2", 0.5, -0.25)),
  out=["comb_1"], note="comb_1 sits beside the spray bottle, comb_2 far away")

sec(H, "region", SRC)
I("the towel on the back of the counter, put it on the trolley",
  put(O("towel"), on(O("trolley")), on(T("back"))),
  scene=sc(table(), ob("towel_1", 0.8, 0.1), ob("towel_2", 0.3, 0.15), ob("trolley_1", 0.5, -0.35, rec=True)),
  out=["towel_1", "trolley_1"], note="the counter is the work surface; towel_1 is at its back (x 0.8)")

sec(H, "multiword", SRC)
I("give me the tail comb off the trolley",
  pick(O("tail comb"), on(O("trolley"))),
  scene=sc(ob("trolley_1", 0.6, 0.1, rec=True), ob("tail-comb_1", 0.6, 0.2, z=0.065), ob("comb_1", 0.6, 0.0, z=0.065),
           ob("tail-comb_2", 0.3, -0.3)),
  out=["tail-comb_1"], note="'tail comb' is one name: on the trolley it is tail-comb_1 (comb_1 is a plain comb)")

sec(H, "comparative", SRC)
I("the spray bottle that's taller than the shampoo",
  pick(O("spray bottle"), A("taller_than", O("shampoo"))),
  scene=sc(ob("spray-bottle_1", 0.4, 0.25, size=(0.07, 0.07, 0.14)), ob("spray-bottle_2", 0.4, -0.1,
           size=(0.08, 0.08, 0.28)), ob("shampoo_1", 0.65, 0.05, size=(0.07, 0.07, 0.2))),
  out=["spray-bottle_2"], note="only spray-bottle_2 (0.28) is taller than the shampoo (0.2)")

sec(H, "cue-scope", SRC)
I("from where I'm standing, the left roller, and put it in the tint bowl",
  put(O("roller"), in_(O("tint bowl")), af=["leftmost"], cue="user"),
  scene=sc(*row("roller", 2, x=0.45, y0=0.2, dy=-0.3), ob("tint-bowl_1", 0.7, 0.0, rec=True), cam=True),
  out=["roller_2", "tint-bowl_1"],
  note="user cue with no posed user reads in the external camera (its left = -y): roller_2")

sec(H, "frame-conflict", SRC)
I("the clip on the left - my left and your left both",
  pick(O("clip"), af=["leftmost"], conflict=["user", "robot"]),
  scene=sc(*row("clip", 2, x=0.5, y0=0.2, dy=-0.4), cam=True),
  out=["defer"], note="two viewers stated together for one side: frame conflict, clarify")

sec(H, "ellipsis", SRC)
I("put the comb on the towel, and the brush too",
  put(O("comb"), on(O("towel"))), put(O("brush"), on(DEST)),
  scene=sc(ob("comb_1", 0.35, 0.25), ob("brush_1", 0.35, -0.1), ob("towel_1", 0.65, 0.05, rec=True)),
  out=["comb_1", "towel_1", "brush_1", "towel_1"], note="'the brush too' = on the same towel")

sec(H, "other", SRC)
I("pop the black comb in the drawer and the other comb on the trolley",
  put(O("comb", "black"), in_(O("drawer"))), put(O("comb", other=True), on(O("trolley"))),
  scene=sc(ob("comb_1", 0.35, 0.25, "black"), ob("comb_2", 0.35, -0.05, "white"), ob("drawer_1", 0.65, 0.25, rec=True),
           ob("trolley_1", 0.65, -0.25, rec=True)),
  out=["comb_1", "drawer_1", "comb_2", "trolley_1"], note="black comb first; 'the other comb' is comb_2")

# ============================================================ farm-stand
SRC = "farm-stand"

sec(H, "plain", SRC)
I("can I get that jar of honey",
  pick(O("honey jar")),
  scene=sc(ob("honey-jar_1", 0.45, 0.15), ob("jam-jar_1", 0.5, -0.15)),
  out=["honey-jar_1"], note="'jar of honey' = honey jar; the jam jar is another kind")
I("stick the melon on the scale love",
  put(O("melon"), on(O("scale"))),
  scene=sc(ob("melon_1", 0.4, 0.2), ob("pumpkin_1", 0.4, -0.2), ob("scale_1", 0.65, 0.0, rec=True)),
  out=["melon_1", "scale_1"], note="the only melon onto the scale (top 0.25 x 0.25 covers the melon)")
I("I'll have the big orange pumpkin",
  pick(O("pumpkin", "orange", "large")),
  scene=sc(ob("pumpkin_1", 0.5, 0.1, "orange", size_attr="large"), ob("squash_1", 0.45, -0.25, "orange")),
  out=["pumpkin_1"], note="the only pumpkin, orange and large")
I("right, egg carton into the crate",
  put(O("egg carton"), in_(O("crate"))),
  scene=sc(ob("egg-carton_1", 0.4, 0.2), ob("crate_1", 0.65, -0.15, rec=True)),
  out=["egg-carton_1", "crate_1"], note="terse verbless put; carton (0.1) fits the crate (0.3)")

sec(H, "ordinal", SRC)
I("the 2nd punnet from the right, cheers",
  pick(O("punnet"), af=[("rightmost", 2)]),
  scene=sc(*row("punnet", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["punnet_2"], note="robot frame only (no camera): rightmost punnet_3, second from the right punnet_2")
I("the first melon from the front",
  pick(O("melon"), af=["frontmost"]),
  scene=sc(*col("melon", 3, y=0.0, x0=0.3, dx=0.22)),
  out=["melon_1"], note="'first from the front' = frontmost; melon_1 nearest the robot")

sec(H, "superlative", SRC)
I("gimme the smallest zucchini you got",
  pick(O("zucchini"), af=["smallest"]),
  scene=sc(ob("zucchini_1", 0.4, 0.2, size=(0.25, 0.06, 0.06)), ob("zucchini_2", 0.5, -0.1, size=(0.12, 0.035, 0.035)),
           ob("zucchini_3", 0.65, 0.2, size=(0.2, 0.05, 0.05))),
  out=["zucchini_2"], note="zucchini_2 is clearly smallest")
I("the onion furthest from the cash box",
  pick(O("onion"), farthest(O("cash box"))),
  scene=sc(ob("onion_1", 0.4, 0.25), ob("onion_2", 0.45, -0.3), ob("cash-box_1", 0.6, 0.35)),
  out=["onion_2"], note="onion_2 is far from the cash box, onion_1 next to it")

sec(H, "middle", SRC)
I("the middle jam jar out of the three",
  pick(O("jam jar"), af=["middle"]),
  scene=sc(*row("jam jar", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["jam-jar_2"], note="three jam jars in a row; 'out of the three' restates the number (no count)")

sec(H, "negation", SRC)
I("the plum that's not in the punnet",
  pick(O("plum"), in_(O("punnet"), neg=True)),
  scene=sc(ob("punnet_1", 0.6, -0.1, rec=True), ob("plum_1", 0.6, -0.1, z=0.03), ob("plum_2", 0.4, 0.25)),
  out=["plum_2"], note="plum_1 lies inside the punnet; plum_2 is loose on the stand")

sec(H, "exclusion", SRC)
I("any squash but the green one",
  pick(O("squash", ex=[X("green")])),
  scene=sc(ob("squash_1", 0.4, 0.2, "green"), ob("squash_2", 0.55, -0.15, "yellow")),
  out=["squash_2"], note="green excluded: squash_2")

sec(H, "attribute", SRC)
I("the yellow zucchini not the green",
  pick(O("zucchini", "yellow", ex=[X("green")])),
  scene=sc(ob("zucchini_1", 0.4, 0.2, "green"), ob("zucchini_2", 0.55, -0.15, "yellow")),
  out=["zucchini_2"], note="yellow, not green")

sec(H, "coordination", SRC)
I("put the cucumber and the onion in the paper bag",
  put(O("cucumber"), in_(O("bag", m="paper"))), put(O("onion"), in_(O("bag", m="paper"))),
  scene=sc(ob("cucumber_1", 0.35, 0.25), ob("onion_1", 0.35, -0.05), ob("bag_1", 0.65, 0.0, "brown",
           material="paper", rec=True), ob("bag_2", 0.65, 0.3, "white", material="plastic", rec=True)),
  out=["cucumber_1", "bag_1", "onion_1", "bag_1"], note="the paper bag (bag_1), not the plastic one; the cucumber's "
                                                       "smaller side 0.05 fits")

sec(H, "plural", SRC)
I("all three onions in the crate please",
  put(O("onion", n=3), in_(O("crate"))),
  scene=sc(*row("onion", 3, x=0.35, y0=0.3, dy=-0.2), ob("crate_1", 0.7, 0.0, rec=True)),
  out=[["onion_1", "onion_2", "onion_3"], "crate_1"] * 3, note="exactly three onions; each into the crate")
I("both plums onto the scale",
  put(O("plum", n=2), on(O("scale"))),
  scene=sc(ob("plum_1", 0.35, 0.2), ob("plum_2", 0.35, 0.0), ob("plum_3", 0.4, -0.25), ob("scale_1", 0.7, 0.0, rec=True)),
  out=["defer"], note="'both' = two but the scene holds three plums: the count does not match, clarify")

sec(H, "pronoun", SRC)
I("now the pumpkin you're holding, set it down on the scale",
  place(HELD, on(O("scale"))),
  scene=sc(ob("pumpkin_1", 0.4, 0.2), ob("pumpkin_2", 0.4, -0.2), ob("scale_1", 0.65, 0.0, rec=True), held="pumpkin_1"),
  out=["scale_1"], note="'the pumpkin you're holding' = the held object (pumpkin_1): only the place")

sec(H, "verb", SRC)
I("bung the spuds in the crate",
  put(O("spud", n="all"), in_(O("crate"))),
  scene=sc(ob("spud_1", 0.35, 0.25, size=(0.09, 0.06, 0.05)), ob("spud_2", 0.35, 0.0, size=(0.09, 0.06, 0.05)),
           ob("crate_1", 0.7, -0.1, rec=True)),
  out=[["spud_1", "spud_2"], "crate_1", ["spud_1", "spud_2"], "crate_1"], note="'bung' = put; bare plural spuds (two)")

sec(H, "verb-unsupported", SRC)
I("peel the label off that honey jar",
  err=True,
  scene=sc(ob("honey-jar_1", 0.5, 0.0)), out=["defer"], note="peeling is unsupported: error")

sec(H, "politeness", SRC)
I("morning! be a sweetheart and pass us the jam jar",
  pick(O("jam jar")),
  scene=sc(ob("jam-jar_1", 0.45, 0.2), ob("honey-jar_1", 0.5, -0.15)),
  out=["jam-jar_1"], note="greeting and vocative consumed")

sec(H, "typo", SRC)
I("pick up the cucumbr behind the melon",
  pick(O("cucumber"), behind(O("melon"))),
  scene=sc(ob("melon_1", 0.4, 0.0), ob("cucumber_1", 0.65, 0.0), ob("cucumber_2", 0.4, 0.3)),
  out=["cucumber_1"], note="'cucumbr' = cucumber; behind = farther from the robot: cucumber_1")

sec(H, "unparsed", SRC)
I("the honey jar that's crystallised a bit",
  pick(O("honey jar"), un=["crystallised a bit"]),
  scene=sc(ob("honey-jar_1", 0.4, 0.2), ob("honey-jar_2", 0.55, -0.15)),
  out=["defer"], note="a condition word with no key: reported, defers")

sec(H, "correction", SRC)
I("the pear, no hang on, I mean the peach",
  pick(O("peach")),
  scene=sc(ob("pear_1", 0.4, 0.2), ob("peach_1", 0.55, -0.15)),
  out=["peach_1"], note="pear retracted: the peach")

sec(H, "relation", SRC)
I("the egg carton on top of the crate",
  pick(O("egg carton"), on(O("crate"))),
  scene=sc(ob("crate_1", 0.6, 0.0, rec=True), ob("egg-carton_1", 0.6, 0.0, z=0.185), ob("egg-carton_2", 0.35, 0.3)),
  out=["egg-carton_1"], note="egg-carton_1 rests on the crate top (z 0.15 + 0.035)")

sec(H, "region", SRC)
I("put the pumpkin at the front right of the table",
  put(O("pumpkin"), on(T("front_right"))),
  scene=sc(table(), ob("pumpkin_1", 0.7, 0.2), ob("melon_1", 0.5, -0.1)),
  out=["pumpkin_1", "table_1"], note="a table region as destination takes on")

sec(H, "multiword", SRC)
I("the egg carton next to the honey jar",
  pick(O("egg carton"), nxt(O("honey jar"))),
  scene=sc(ob("egg-carton_1", 0.45, 0.3), ob("honey-jar_1", 0.45, 0.14), ob("egg-carton_2", 0.5, -0.25),
           ob("jar_1", 0.6, -0.05)),
  out=["egg-carton_1"], note="egg-carton_1 beside the honey jar")

sec(H, "comparative", SRC)
I("the melon that is bigger than the pumpkin",
  pick(O("melon"), A("larger_than", O("pumpkin"))),
  scene=sc(ob("melon_1", 0.4, 0.25, size=(0.12, 0.12, 0.1)), ob("melon_2", 0.4, -0.1, size=(0.3, 0.3, 0.25)),
           ob("pumpkin_1", 0.7, 0.1, size=(0.2, 0.2, 0.17))),
  out=["melon_2"], note="only melon_2 is larger than the pumpkin")

sec(H, "cue-scope", SRC)
I("on your left, the punnet, put it on the scale",
  put(O("punnet"), on(O("scale")), af=["leftmost"], cue="robot"),
  scene=sc(*row("punnet", 2, x=0.4, y0=0.2, dy=-0.35), ob("scale_1", 0.7, 0.0, rec=True), cam=True),
  out=["punnet_1", "scale_1"], note="robot cue on both primitives: punnet_1 (y 0.2)")

sec(H, "frame-conflict", SRC)
I("the right melon, my right and your right",
  pick(O("melon"), af=["rightmost"], conflict=["user", "robot"]),
  scene=sc(*row("melon", 2, x=0.5, y0=0.2, dy=-0.4), cam=True),
  out=["defer"], note="two viewers for one side and no choice: frame conflict, clarify")

sec(H, "ellipsis", SRC)
I("onion in the bag, and the cucumber as well",
  put(O("onion"), in_(O("bag"))), put(O("cucumber"), in_(DEST)),
  scene=sc(ob("onion_1", 0.35, 0.2), ob("cucumber_1", 0.35, -0.1), ob("bag_1", 0.65, 0.05, rec=True)),
  out=["onion_1", "bag_1", "cucumber_1", "bag_1"], note="'as well' = in the same bag")

sec(H, "other", SRC)
I("the green squash on the scale and then the other one back in the crate",
  put(O("squash", "green"), on(O("scale"))), put(O("squash", other=True), in_(O("crate"))),
  scene=sc(ob("squash_1", 0.35, 0.2, "green"), ob("squash_2", 0.35, -0.1, "yellow"), ob("scale_1", 0.65, 0.25, rec=True),
           ob("crate_1", 0.65, -0.2, rec=True)),
  out=["squash_1", "scale_1", "squash_2", "crate_1"], note="'the other one' = the other squash; 'back' consumed")
