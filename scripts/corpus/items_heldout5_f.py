"""Heldout5 split, part F (F7): the sms voice (text messages to a home robot: abbreviations,
no capitals, emoji) and the accented-asr voice (speech recognition of a non-native
speaker: misrecognised words, dropped articles, wrong prepositions, no punctuation).
Conventions: see items_heldout5_d.py's docstring (and the README); besides:

- "what is" / "what have" / "which not" as a relative marker = "that is" / "that has" /
  "that is not" (the relative word is a function word, not part of a span).
- "him" / "her" for an object = it (L1 transfer of grammatical gender).
- "keep X in / on Y" = put X in / on Y (an L1 / regional use of keep); "bring X for me" =
  bring me X (a pick).
- "also" after a coordinated object = too ("... then the knife also").
- "the both X" = both X (count 2); a singular head after a count ("both glass") is the
  same noun.
- "4 me" = for me (a chat spelling after a handing verb, not a count).
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout5"
SMS = "sms"
ASR = "accented-asr"


def sink(x=0.6, y=-0.25):
    return o("sink_1", x, y, size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)


def table():
    return o("table_1", 0.5, 0.0, z=-0.01, graspable=False)


# --------------------------------------------------------------- plain (sms)
sec(H, "plain", SMS, first=101)
I("pls grab the blue mug thx", pick(O("mug", c="blue")),
  scene=S(o("mug_1", 0.45, 0.2, "blue"), o("mug_2", 0.45, -0.2, "white")), out=["mug_1"], note="pls / thx consumed")
I("can u put the banana in the bowl 🙏", put(O("banana"), in_(O("bowl"))),
  scene=S(o("banana_1", 0.4, 0.25), o("bowl_1", 0.6, -0.2, size=(0.2, 0.2, 0.07))), out=["banana_1", "bowl_1"],
  note="emoji consumed; banana .05 wide fits the .2 bowl")
I("put the milk in the fridge pls", put(O("milk"), in_(O("fridge"))),
  scene=S(o("milk_1", 0.4, 0.3), o("fridge_1", 0.7, -0.3, size=(0.4, 0.4, 0.6), receptacle=True, graspable=False)),
  out=["milk_1", "fridge_1"], note="plain put")
I("grab the charger k thx", pick(O("charger")),
  scene=S(o("charger_1", 0.45, 0.1, size=(0.06, 0.04, 0.03)), o("phone_1", 0.45, -0.2, size=(0.15, 0.07, 0.01))),
  out=["charger_1"], note="'k thx' consumed")
I("move the plant to the shelf :)", put(O("plant"), on(O("shelf"))),
  scene=S(o("plant_1", 0.4, 0.25, size=(0.12, 0.12, 0.2)), o("shelf_1", 0.65, -0.2, size=(0.25, 0.5, 0.3), receptacle=True, graspable=False)),
  out=["plant_1", "shelf_1"], note="'to' a support = on; emoticon consumed")
I("put teh remote on the tray", put(O("remote"), on(O("tray"))),
  scene=S(o("remote_1", 0.4, 0.25, size=(0.15, 0.05, 0.02)), o("tray_1", 0.6, -0.2)), out=["remote_1", "tray_1"],
  note="'teh' = the")
I("need the scissors asap", pick(O("scissors")),
  scene=S(o("scissors_1", 0.45, 0.1), o("tape_1", 0.45, -0.2, size=(0.1, 0.1, 0.05))), out=["scissors_1"],
  note="'need the X' = I need the X = pick; asap filler")
I("toss the can in the recycling bin", put(O("can"), in_(O("recycling bin"))),
  scene=S(o("can_1", 0.4, 0.25), o("recycling-bin_1", 0.65, -0.25, size=(0.3, 0.3, 0.35), receptacle=True, graspable=False)),
  out=["can_1", "recycling-bin_1"], note="toss into = put")
I("pick up the red cup rn", pick(O("cup", c="red")),
  scene=S(o("cup_1", 0.45, 0.2, "green"), o("cup_2", 0.45, -0.2, "red")), out=["cup_2"], note="'rn' filler")
I("yo robot put the keys in the bowl 👍", put(O("key", n="all"), in_(O("bowl"))),
  scene=S(o("key_1", 0.4, 0.3, size=(0.06, 0.025, 0.01)), o("key_2", 0.4, 0.15, size=(0.06, 0.025, 0.01)),
          o("bowl_1", 0.6, -0.2)), out=[["key_1", "key_2"], "bowl_1", ["key_1", "key_2"], "bowl_1"],
  note="bare plural = count all; vocative and emoji consumed")

# --------------------------------------------------------------- plain (accented asr)
sec(H, "plain", ASR, first=101)
I("pick up red apple", pick(O("apple", c="red")),
  scene=S(o("apple_1", 0.45, 0.2, "green"), o("apple_2", 0.45, -0.2, "red")), out=["apple_2"], note="dropped article")
I("put cup at the tray", put(O("cup"), on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.25), o("tray_1", 0.6, -0.2)), out=["cup_1", "tray_1"], note="'at' a support = on (part D convention)")
I("please take bottle and put inside of box", put(O("bottle"), in_(O("box"))),
  scene=S(o("bottle_1", 0.4, 0.25), o("box_1", 0.6, -0.2, size=(0.25, 0.2, 0.15), receptacle=True)),
  out=["bottle_1", "box_1"], note="'inside of' = in; bottle .07 fits")
I("give me the read marker", pick(O("marker", c="red")),
  scene=S(o("marker_1", 0.45, 0.2, "black"), o("marker_2", 0.45, -0.2, "red")), out=["marker_2"], note="'read' = red (homophone)")
I("put the spoon in to the bowl", put(O("spoon"), in_(O("bowl"))),
  scene=S(o("spoon_1", 0.4, 0.25), o("bowl_1", 0.6, -0.2, size=(0.18, 0.18, 0.07))), out=["spoon_1", "bowl_1"],
  note="'in to' = into; spoon .03 wide fits")
I("bring the ball for me", pick(O("ball")),
  scene=S(o("ball_1", 0.45, 0.1), o("cup_1", 0.45, -0.2)), out=["ball_1"], note="'bring X for me' = bring me X")
I("take the lemon from plate", pick(O("lemon"), on(O("plate"))),
  scene=S(o("plate_1", 0.45, 0.2), o("lemon_1", 0.45, 0.2, z=0.05), o("lemon_2", 0.45, -0.2)), out=["lemon_1"],
  note="'from' a support = on; lemon_1 lies on the plate")
I("put the glass on to the shelf", put(O("glass"), on(O("shelf"))),
  scene=S(o("glass_1", 0.4, 0.25), o("shelf_1", 0.65, -0.2, size=(0.25, 0.5, 0.3), receptacle=True, graspable=False)),
  out=["glass_1", "shelf_1"], note="'on to' = onto")
I("pick up the blew cup", pick(O("cup", c="blue")),
  scene=S(o("cup_1", 0.45, 0.2, "blue"), o("cup_2", 0.45, -0.2, "yellow")), out=["cup_1"], note="'blew' = blue")
I("grab the bowl what is green", pick(O("bowl", c="green")),
  scene=S(o("bowl_1", 0.45, 0.2, "white"), o("bowl_2", 0.45, -0.2, "green")), out=["bowl_2"], note="'what is' = 'that is'")

# --------------------------------------------------------------- ordinal
sec(H, "ordinal", SMS, first=101)
I("grab the 2nd cup frm the left", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_2"], note="'frm' = from; robot only")
sec(H, "ordinal", ASR, first=101)
I("take second cup from left side", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 3)), out=["cup_2"], note="dropped articles; the second of three is the same from either side")

# --------------------------------------------------------------- superlative
sec(H, "superlative", SMS, first=101)
I("the biggest bowl pls", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.45, 0.2, size=(0.22, 0.22, 0.09)), o("bowl_2", 0.45, -0.15, size=(0.12, 0.12, 0.05))),
  out=["bowl_1"], note="bare phrase")
sec(H, "superlative", ASR, first=101)
I("give me most big box", pick(O("box"), af=["largest"]),
  scene=S(o("box_1", 0.45, 0.25, size=(0.1, 0.08, 0.08)), o("box_2", 0.45, -0.05, size=(0.25, 0.2, 0.2))),
  out=["box_2"], note="'most big' = largest")

# --------------------------------------------------------------- middle
sec(H, "middle", ASR, first=101)
I("take cup in the middle", pick(O("cup"), af=["middle"]),
  scene=S(*row("cup", 3)), out=["cup_2"], note="middle of three")
sec(H, "middle", SMS, first=101)
I("the middle one of the 3 jars plz", pick(O("jar"), af=["middle"]),
  scene=S(*row("jar", 3, dy=-0.15)), out=["jar_2"], note="'of the 3' no count")

# --------------------------------------------------------------- negation
sec(H, "negation", ASR, first=101)
I("take the cup which not in the sink", pick(O("cup"), in_(O("sink"), neg=True)),
  scene=S(sink(0.55, 0.2), o("cup_1", 0.55, 0.2, z=0.06), o("cup_2", 0.4, -0.25)), out=["cup_2"],
  note="'which not in' = that is not in; cup_1 stands in the sink")
sec(H, "negation", SMS, first=101)
I("the mug thats not on the shelf", pick(O("mug"), on(O("shelf"), neg=True)),
  scene=S(o("shelf_1", 0.65, 0.2, size=(0.25, 0.4, 0.3), receptacle=True, graspable=False),
          o("mug_1", 0.65, 0.2, z=0.35), o("mug_2", 0.4, -0.25)), out=["mug_2"], note="mug_1 stands on the shelf (top .30)")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", SMS, first=101)
I("not the red one, the green mug", pick(O("mug", c="green", ex=[X(c="red")])),
  scene=S(o("mug_1", 0.45, 0.2, "red"), o("mug_2", 0.45, -0.2, "green")), out=["mug_2"],
  note="README: a correction marked by 'not' stays an exclusion")
sec(H, "exclusion", ASR, first=101)
I("give me any pen except blue", pick(O("pen", ex=[X(c="blue")])),
  scene=S(o("pen_1", 0.45, 0.2, "blue", size=(0.14, 0.01, 0.01)), o("pen_2", 0.45, -0.2, "black", size=(0.14, 0.01, 0.01))),
  out=["pen_2"], note="bare colour after except")

# --------------------------------------------------------------- other
sec(H, "other", ASR, first=101)
I("put red cup on tray and other cup in sink", put(O("cup", c="red"), on(O("tray"))),
  put(O("cup", other=True), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.3, "red"), o("cup_2", 0.35, 0.1, "white"), o("tray_1", 0.7, 0.25), sink(0.6, -0.3)),
  out=["cup_1", "tray_1", "cup_2", "sink_1"], note="'other cup' = not the red one just moved")

# --------------------------------------------------------------- correction
sec(H, "correction", SMS, first=101)
I("the blue cup.. no the green one", pick(O("cup", c="green")),
  scene=S(o("cup_1", 0.45, 0.2, "blue"), o("cup_2", 0.45, -0.2, "green")), out=["cup_2"], note="self-correction")
sec(H, "correction", ASR, first=101)
I("put the pear on red plate no no the blue plate", put(O("pear"), on(O("plate", c="blue"))),
  scene=S(o("pear_1", 0.35, 0.3), o("plate_1", 0.65, 0.2, "red"), o("plate_2", 0.65, -0.2, "blue")),
  out=["pear_1", "plate_2"], note="the destination is corrected")
I("take bottle on left my left no your left", pick(O("bottle"), af=["leftmost"], cue="robot"),
  scene=S(*row("bottle", 3), user=True), out=["bottle_1"], note="the frame is corrected: 'your left' = robot left = +y")

# --------------------------------------------------------------- comparative
sec(H, "comparative", ASR, first=101)
I("take the bottle more tall than the can", pick(O("bottle"), A("taller_than", O("can"))),
  scene=S(o("can_1", 0.45, 0.0), o("bottle_1", 0.45, 0.2, size=(0.07, 0.07, 0.25)), o("bottle_2", 0.45, -0.2, size=(0.07, 0.07, 0.08))),
  out=["bottle_1"], note="'more tall than' = taller_than; can .12")

# --------------------------------------------------------------- relation
sec(H, "relation", ASR, first=101)
I("put the apple near of the plate", put(O("apple"), near(O("plate"))),
  scene=S(o("apple_1", 0.35, 0.3), o("plate_1", 0.6, -0.2)), out=["apple_1", "plate_1"], note="'near of' = near")
sec(H, "relation", SMS, first=101)
I("grab the cup nxt 2 the laptop", pick(O("cup"), nxt(O("laptop"))),
  scene=S(o("laptop_1", 0.5, 0.25, size=(0.3, 0.22, 0.02)), o("cup_1", 0.5, 0.07), o("cup_2", 0.45, -0.3)),
  out=["cup_1"], note="'nxt 2' = next to; cup_1 is 3 cm from the laptop's edge")

# --------------------------------------------------------------- part
sec(H, "part", ASR, first=101)
I("put spoon in top drawer", put(O("spoon"), in_(O("drawer", part="top drawer"))),
  scene=S(o("spoon_1", 0.4, -0.25), o("cabinet_1", 0.7, 0.2, size=(0.3, 0.32, 0.4), graspable=False),
          o("drawer_1", 0.7, 0.2, part="top drawer", part_of="cabinet_1", size=(0.28, 0.3, 0.1), z=0.33, graspable=False, receptacle=True),
          o("drawer_2", 0.7, 0.2, part="bottom drawer", part_of="cabinet_1", size=(0.28, 0.3, 0.1), z=0.1, graspable=False, receptacle=True)),
  out=["spoon_1", "drawer_1"], note="dropped articles; part without its parent")

# --------------------------------------------------------------- multiword
sec(H, "multiword", ASR, first=101)
I("put the tea bag in cup", put(O("tea bag"), in_(O("cup"))),
  scene=S(o("tea-bag_1", 0.4, 0.25, size=(0.05, 0.05, 0.01)), o("cup_1", 0.6, -0.2, receptacle=True)),
  out=["tea-bag_1", "cup_1"], note="multi-word name")
sec(H, "multiword", SMS, first=101)
I("pls put the phone charger in the drawer", put(O("phone charger"), in_(O("drawer"))),
  scene=S(o("phone-charger_1", 0.4, 0.25, size=(0.06, 0.04, 0.03)), o("drawer_1", 0.6, -0.2, receptacle=True, graspable=False)),
  out=["phone-charger_1", "drawer_1"], note="multi-word name")

# --------------------------------------------------------------- attribute
sec(H, "attribute", ASR, first=101)
I("take the small plastic bottle", pick(O("bottle", s="small", m="plastic")),
  scene=S(o("bottle_1", 0.45, 0.25, material="plastic", size_attr="large", size=(0.09, 0.09, 0.3)),
          o("bottle_2", 0.45, 0.0, material="plastic", size_attr="small", size=(0.06, 0.06, 0.15)),
          o("bottle_3", 0.45, -0.25, material="glass", size_attr="small", size=(0.06, 0.06, 0.15))),
  out=["bottle_2"], note="size and material")

# --------------------------------------------------------------- region
sec(H, "region", SMS, first=101)
I("put the phone on the right side of the table", put(O("phone"), on(T("right"))),
  scene=S(table(), o("phone_1", 0.45, 0.3, size=(0.15, 0.07, 0.01)), cam=False), out=["phone_1", "table_1"],
  note="robot only; region destination = the table")
sec(H, "region", ASR, first=101)
I("put the cup in centre of table", put(O("cup"), on(T("center"))),
  scene=S(table(), o("cup_1", 0.2, 0.4)), out=["cup_1", "table_1"], note="'centre of table' = region center (frame-free)")

# --------------------------------------------------------------- coordination
sec(H, "coordination", ASR, first=101)
I("put the apple in bowl and the orange in basket", put(O("apple"), in_(O("bowl"))), put(O("orange"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.3), o("orange_1", 0.35, 0.1), o("bowl_1", 0.65, 0.2), o("basket_1", 0.6, -0.3, receptacle=True)),
  out=["apple_1", "bowl_1", "orange_1", "basket_1"], note="two puts")
sec(H, "coordination", SMS, first=101)
I("put the apple n the pear on the plate", put(O("apple"), on(O("plate"))), put(O("pear"), on(O("plate"))),
  scene=S(o("apple_1", 0.35, 0.3), o("pear_1", 0.35, 0.1), o("plate_1", 0.6, -0.2, size=(0.26, 0.26, 0.02))),
  out=["apple_1", "plate_1", "pear_1", "plate_1"], note="'n' = and; shared destination repeated (part D convention)")

# --------------------------------------------------------------- plural
sec(H, "plural", ASR, first=101)
I("put the both glass on the tray", put(O("glass", n=2), on(O("tray"))),
  scene=S(o("glass_1", 0.35, 0.3), o("glass_2", 0.35, 0.1), o("tray_1", 0.65, -0.2)),
  out=[["glass_1", "glass_2"], "tray_1", ["glass_1", "glass_2"], "tray_1"], note="'the both glass' = both glasses")
sec(H, "plural", SMS, first=101)
I("put all the socks in the basket", put(O("sock", n="all"), in_(O("basket"))),
  scene=S(o("sock_1", 0.35, 0.3, size=(0.12, 0.06, 0.02)), o("sock_2", 0.35, 0.1, size=(0.12, 0.06, 0.02)),
          o("basket_1", 0.6, -0.3, receptacle=True)), out=[["sock_1", "sock_2"], "basket_1", ["sock_1", "sock_2"], "basket_1"],
  note="count all")
I("grab both remotes", pick(O("remote", n=2)),
  scene=S(o("remote_1", 0.45, 0.2, size=(0.15, 0.05, 0.02)), o("remote_2", 0.45, -0.2, size=(0.15, 0.05, 0.02))),
  out=[["remote_1", "remote_2"], "defer"], note="one gripper: a plural pick with no place executes one member, then defers")

# --------------------------------------------------------------- ellipsis
sec(H, "ellipsis", ASR, first=101)
I("put the fork in drawer then knife also", put(O("fork"), in_(O("drawer"))), put(O("knife"), in_(DEST)),
  scene=S(o("fork_1", 0.35, 0.3), o("knife_1", 0.35, 0.15), o("drawer_1", 0.6, -0.2, receptacle=True, graspable=False)),
  out=["fork_1", "drawer_1", "knife_1", "drawer_1"], note="'also' = too: the same drawer")
sec(H, "ellipsis", SMS, first=101)
I("put the fork in the drawer n the spoon as well", put(O("fork"), in_(O("drawer"))), put(O("spoon"), in_(DEST)),
  scene=S(o("fork_1", 0.35, 0.3), o("spoon_1", 0.35, 0.15), o("drawer_1", 0.6, -0.2, receptacle=True, graspable=False)),
  out=["fork_1", "drawer_1", "spoon_1", "drawer_1"], note="'as well' = the previous destination")

# --------------------------------------------------------------- pronoun
sec(H, "pronoun", SMS, first=101)
I("grab the towel n put it in the basket", put(O("towel"), in_(O("basket"))),
  scene=S(o("towel_1", 0.4, 0.25, size=(0.2, 0.15, 0.04)), o("basket_1", 0.6, -0.25, receptacle=True)),
  out=["towel_1", "basket_1"], note="'n' = and; it = the towel; towel .15 fits the .22 basket")
sec(H, "pronoun", ASR, first=101)
I("take the book and put him on the shelf", put(O("book"), on(O("shelf"))),
  scene=S(o("book_1", 0.4, 0.25), o("shelf_1", 0.65, -0.2, size=(0.25, 0.5, 0.3), receptacle=True, graspable=False)),
  out=["book_1", "shelf_1"], note="'him' = it")

# --------------------------------------------------------------- cue-scope
sec(H, "cue-scope", SMS, first=101)
I("frm my side: put the left mug on the right plate", put(O("mug"), on(O("plate")), af=["leftmost"], daf=["rightmost"], cue="user"),
  scene=S(o("mug_1", 0.35, 0.3), o("mug_2", 0.35, 0.1), o("plate_1", 0.65, 0.2), o("plate_2", 0.65, -0.25), user=True),
  out=["mug_2", "plate_1"], note="user across: user left = -y (mug_2 of the two), user right = +y (plate_1)")

# --------------------------------------------------------------- frame-conflict
sec(H, "frame-conflict", SMS, first=101)
I("grab the left bottle (my left, ur left)", pick(O("bottle"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*row("bottle", 3), user=True), out=["defer"], note="two frames stated for one side: clarify")

# --------------------------------------------------------------- verb
sec(H, "verb", ASR, first=101)
I("keep the apple in the basket", put(O("apple"), in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.25), o("basket_1", 0.6, -0.25, receptacle=True)), out=["apple_1", "basket_1"],
  note="'keep X in Y' = put")
sec(H, "verb", SMS, first=101)
I("chuck the wrapper in the bin", put(O("wrapper"), in_(O("bin"))),
  scene=S(o("wrapper_1", 0.4, 0.25, size=(0.08, 0.05, 0.01)), o("bin_1", 0.6, -0.25, size=(0.25, 0.25, 0.25), receptacle=True)),
  out=["wrapper_1", "bin_1"], note="chuck into = toss into = put")

# --------------------------------------------------------------- verb-unsupported
sec(H, "verb-unsupported", SMS, first=101)
I("turn off the lamp pls", err=True, scene=S(o("lamp_1", 0.5, 0.2, size=(0.15, 0.15, 0.4))), out=["defer"], note="unsupported")
I("put the cup on the tray n turn off the lights", put(O("cup"), on(O("tray"))), top=["turn off the lights"],
  scene=S(o("cup_1", 0.4, 0.25), o("tray_1", 0.6, -0.2)), out=["cup_1", "tray_1"],
  note="trailing unsupported clause: top-level span; the put executes")
sec(H, "verb-unsupported", ASR, first=101)
I("please open the window", err=True, note="open is unsupported")
I("push the box little bit", err=True, scene=S(o("box_1", 0.45, 0.0)), out=["defer"], note="push is unsupported")

# --------------------------------------------------------------- unparsed
sec(H, "unparsed", SMS, first=101)
I("grab the mug w the cat on it", pick(O("mug"), un=["cat on it"]),
  scene=S(o("mug_1", 0.45, 0.2), o("mug_2", 0.45, -0.2)), out=["defer"], note="'w' = with; the print is reported")
sec(H, "unparsed", ASR, first=101)
I("take the cup what have coffee inside", pick(O("cup"), un=["coffee inside"]),
  scene=S(o("cup_1", 0.45, 0.2), o("cup_2", 0.45, -0.2)), out=["defer"], note="contents clause reported ('what have' = that has: function words, the span starts at 'coffee')")

# --------------------------------------------------------------- more everyday plain requests
sec(H, "plain", SMS, first=101)
I("plz hand me the green apple ty", pick(O("apple", c="green")),
  scene=S(o("apple_1", 0.45, 0.2, "red"), o("apple_2", 0.45, -0.2, "green")), out=["apple_2"], note="plz / ty consumed")
I("put the bread on the plate xx", put(O("bread"), on(O("plate"))),
  scene=S(o("bread_1", 0.4, 0.25, size=(0.12, 0.1, 0.05)), o("plate_1", 0.6, -0.2)), out=["bread_1", "plate_1"],
  note="'xx' is a sign-off, consumed")
I("can u grab the water bottle 4 me", pick(O("water bottle")),
  scene=S(o("water-bottle_1", 0.45, 0.2, size=(0.07, 0.07, 0.24)), o("mug_1", 0.45, -0.2)), out=["water-bottle_1"],
  note="'4 me' = for me (a chat spelling, not a count): bring me X")
I("throw the banana peel in the trash", put(O("banana peel"), in_(O("trash"))),
  scene=S(o("banana-peel_1", 0.4, 0.25, size=(0.15, 0.06, 0.02)), o("trash_1", 0.6, -0.25, size=(0.3, 0.3, 0.35), receptacle=True, graspable=False)),
  out=["banana-peel_1", "trash_1"], note="throw ... in = toss in = put")
sec(H, "plain", ASR, first=101)
I("put the orange in basket please", put(O("orange"), in_(O("basket"))),
  scene=S(o("orange_1", 0.4, 0.25), o("basket_1", 0.6, -0.25, receptacle=True)), out=["orange_1", "basket_1"],
  note="dropped article")
I("take the knife and put in drawer", put(O("knife"), in_(O("drawer"))),
  scene=S(o("knife_1", 0.4, 0.25), o("drawer_1", 0.6, -0.2, receptacle=True, graspable=False)), out=["knife_1", "drawer_1"],
  note="the dropped object pronoun of 'put in drawer' is the held knife")
I("give me the green lime", pick(O("lime", c="green")),
  scene=S(o("lime_1", 0.45, 0.2, "green"), o("lime_2", 0.45, -0.2, "yellow")), out=["lime_1"], note="colour")
sec(H, "plain", "benchmark-paraphrase-4", first=101)
I("move the yellow sponge onto the blue towel", put(O("sponge", c="yellow"), on(O("towel", c="blue"))),
  scene=S(o("sponge_1", 0.35, 0.3, "yellow"), o("sponge_2", 0.35, 0.1, "green"),
          o("towel_1", 0.65, -0.25, "blue", size=(0.3, 0.2, 0.01), receptacle=True), o("towel_2", 0.65, 0.2, "white", size=(0.3, 0.2, 0.01), receptacle=True)),
  out=["sponge_1", "towel_1"], note="colours pick both the object and the destination")
I("put the corn in the pot", put(O("corn"), in_(O("pot"))),
  scene=S(o("corn_1", 0.4, 0.25, size=(0.15, 0.05, 0.05)), o("pot_1", 0.6, -0.2, receptacle=True)), out=["corn_1", "pot_1"],
  note="corn .05 wide fits the .2 pot")
I("place the bowl on the stove", put(O("bowl"), on(O("stove"))),
  scene=S(o("bowl_1", 0.35, 0.3), o("stove_1", 0.6, -0.2, graspable=False)), out=["bowl_1", "stove_1"], note="plain put")
sec(H, "plain", "crowd-2", first=101)
I("the red can please", pick(O("can", c="red")),
  scene=S(o("can_1", 0.45, 0.25, "silver"), o("can_2", 0.45, 0.0, "red"), o("can_3", 0.45, -0.25, "green")),
  out=["can_2"], note="bare phrase with politeness")
