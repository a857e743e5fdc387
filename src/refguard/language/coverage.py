"""The "no word silently dropped" checker: instruction + program -> the content words lost.

Written independently of the parser's internals (it reads only the instruction text, the
:class:`~refguard.language.query.Program` and the shared lexicon data), so that it can
catch what the parser drops. The rule (issue 9, item 1):

    every content word of the instruction is either inside one of the program's
    ``unparsed`` spans (character offsets), or *explained* by the program.

**Content words.** The instruction is split into word tokens (letters, with ``'s`` /
``n't`` / ``'m``... split off; ordinals such as ``2nd`` and bare numbers are kept; a
hyphen separates words). Politeness, filler and manner phrases ("could you", "for me",
"thank you", "carefully", "real quick"...) are removed first, then every token in
:data:`STOP_WORDS` (determiners, prepositions, auxiliaries, conjunctions, generic heads
such as "one" / "thing") is skipped. What remains are the content words.

**Explained.** The program supplies a set of meaning keys (:func:`program_keys`):

- ``w:<word>`` for every word of every category, part name and attribute value at any
  depth (targets, anchors, ``exclude`` entries, ``part_of``), in singular form, plus the
  words of the lexicon synonyms of those categories;
- ``color:<v>`` / ``size:<v>`` / ``<key>:<v>`` per attribute; ``rel:<relation>`` per
  anchor; ``af:<relation>`` per anchor-free constraint; ``rank:<k>`` for every rank k;
  ``neg`` per exclude entry or negated anchor; ``other``; ``count:<n>``; ``ref:held`` /
  ``ref:destination``; ``region:<r>``; ``cue:<c>`` for the frame cue and every
  ``frame_conflict`` cue; ``act:pick`` / ``act:place``;
- meta keys: ``anyrel`` (some anchor), ``anyaf`` (some anchor-free constraint), ``anycue``
  (a cue stated), ``anydir`` (anything read along a side: directional relation or
  anchor-free constraint, non-centre region, cue), ``anyregion``, ``multi`` (two or more
  primitives: a pronoun may have been resolved to its antecedent).

Each content word maps to candidate keys (:func:`word_keys`: the tables in this module
plus the lexicon's colour / size / material / category words); it is explained when one
candidate is supplied. Misspellings one edit away (words of 4+ letters) from a supplied
word are explained too. Words whose meaning decides *which* object is meant are counted,
not just looked up (:data:`COUNTED_CLASSES` and the side words): colours, materials,
sizes, ordinals, negations, and left / right / front / back / middle / center. The k-th
occurrence of such a word needs k supplying constructs ("the red cup on the red plate"
needs two red phrases, "the middle mug on the middle plate" two ``middle``; a
``{"ref": "held"}`` re-supplies the attributes of the object picked before it; a region
such as ``back_left`` supplies both its words; a ``frame_conflict`` lets a side be restated
once: "left of the bowl, my left, from your view"; a side after a possessive cue word is
not counted: "the leftmost cup on my left" states one side).

Context rules (each in :func:`content_words` or :func:`check`): "next" is a relation only
before "to"; "right next to", "farthest to the left", "the far left" take their meaning
from the side word; "first, ..." before a verb is a sequence marker; "but not" is one
negation; "put it back" is a particle; "you" / "the robot" as the subject of a verb is
not a cue; "you" / "your" before holding / have / got / gripper is the held object; "me"
after a giving verb ("hand me") is the action, else the user's viewpoint; "as I see it"
and "from where I stand" state the user cue; "on top of" is ``on``; "last ... from the
left" accepts the opposite extreme.

Spans are checked too: a span whose ``text`` is not ``instruction[start:end]``, whose
offsets fall outside the instruction, or that a primitive carries but the program-level
``unparsed`` (the union) lacks, is reported in ``bad_spans``.

API: :func:`check` (one instruction) and :func:`check_corpus` / :class:`CorpusCoverage`
(many; used by tests and ``refguard bench parse``).
"""

from __future__ import annotations

import re
import unicodedata
from collections import Counter
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Iterable, Mapping

from ..errors import QueryError
from .lexicon import Lexicon, english_pos, load_lexicon
from .query import ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL, SUPERLATIVE, ObjectPhrase, Program, Span

# ----------------------------------------------------------------------------------------
# Word classes (defined here, independently of the parser's tables)
# ----------------------------------------------------------------------------------------

#: Multi-word politeness / filler / manner phrases removed before the word check (regexes
#: over the lower-cased text; word boundaries are added).
FILLER_PHRASES = (
    # formal request frames, longest first ("it is requested that the robot ...")
    r"i (?:would |will )?(?:ask|request|suggest|propose) that you",
    r"it is (?:requested|required|asked|desired) that (?:the robot|you)",
    r"(?:the|your|this) (?:task|objective|assignment) consists? (?:of|in)",
    r"(?:the|your|our) (?:objective|aim|task|assignment) is to", r"(?:afore|above ?)mentioned",
    r"asap", r"ought to(?: be)?", r"(?:^|(?<=[,.;!?] ))\s*having(?= [a-z]+(?:ed|ught|ook|ot|ut)\b)", r"relative to(?= (?:my|your|the robot's|the robots|its|the camera's) (?:own )?"
    r"(?:frame|perspective|view|viewpoint|point of view|side|position))",
    r"(?:could|can|would|will|do) (?:you|u|ya)(?: please| pls| plz| kindly)?(?: mind(?: terribly)?)?",
    r"would you be so kind (?:as )?to", r"be so kind (?:as to|and|to)",
    r"i(?:'d| would) (?:like|love) (?:for )?you to", r"i (?:need|want) (?:you|the robot) to",
    r"(?:i(?:'d| would) )?appreciate it if you(?: could)?", r"i(?:'d| would) like to",
    r"you (?:should|need to|must|can|could|will|have to)", r"thank you", r"for me", r"for us",
    r"for (?:you|u)(?=\s*[.!?]*\s*$)",
    r"real quick", r"right (?:now|away)", r"at once", r"as well", r"if (?:you can|you could|possibly|possible)",
    r"when you can", r"go ahead and", r"go on and", r"try to", r"try and", r"make sure (?:to|you)",
    r"help me(?: to)?", r"let(?:'s| us)", r"one more time", r"once more", r"be careful", r"with care",
    r"(?:the|our|your) next (?:step|thing(?: to do)?|job|move) is(?: to)?", r"all (?:i|we|you) (?:need|have|want|got) to do is",
    r"(?:your|our|the) (?:job|plan|idea|goal|task here) is to", r"next up", r"up next", r"here we go",
    r"what (?:i|we|you) do (?:next|now) is",
    r"(?:can|could|would|will) (?:somebody|someone|anyone|anybody)", r"you know(?: what)?", r"y'know",
    r"no,? wait(?:,? no)?", r"wait,? no",
    r"(?:i'm |i am )?not (?:sure|certain)", r"i (?:don't|do not) know", r"i dunno", r"dunno", r"no idea",
    r"i'm guessing", r"i am guessing", r"if i remember right", r"i believe so",
    r"(?:(?:do|would|did) )?you (?:want|need|would like|'d like) me to", r"(?:shall|should) i", r"(?:want|need) me to",
    r"(?:i )?beg your pardon", r"pardon me", r"excuse me", r"(?:no )?(?:hang|hold) on(?: a second)?(?= *[,.;!?])",
    r"(?:strike|disregard|belay|cancel) that", r"on second thoughts?", r"let me rephrase", r"silly me", r"whoops",
    r"i mean", r"i meant", r"i think", r"i guess", r"(?:i was |i am |i'm )?(?:referring to|talking about|thinking of)",
    r"(?:hey|hi|hello|ok|okay|yo)?\s*robot\s*(?=,)",
    r"^\s*(?:hey|hi|hello|ok|okay|yo)\s+robot\b", r"looking at it",
    r"after (?:that|this)", r"once (?:that is|that's|you are|you're) done", r"when (?:that is|that's) done",
    r"you are (?:kindly )?(?:requested|asked|required|instructed) to", r"you are to",
    r"the robot (?:is (?:requested )?to|should|must|will|shall)", r"(?:please |kindly )?proceed to",
    r"(?:please )?ensure that you", r"it is required that you", r"it would be (?:great|nice) if you could",
    r"i (?:request that you|would ask you to|ask you to)", r"may i ask you to", r"be sure to", r"remember to",
    r"(?:don't|do not) forget to", r"(?:your|the) task is to", r"^\s*(?:hey |ok |okay )?robot\b",
    r"all the way(?= (?:(?:to|on|at) )?(?:the |my |your )?(?:left|right|front|back)\b)",
    r"it is (?:requested|required|necessary) that", r"(?:please )?see to it that", r"make sure that",
    r"(?:please )?ensure that", r"i would like it if",
    r"(?:would|is) it (?:be )?possible (?:for (?:you|u) )?to", r"i(?:'d| would) love it if you (?:could|would)",
    r"that(?:'d| would) be (?:brilliant|great|lovely|perfect|wonderful|fantastic|awesome|amazing)",
    r"let me (?:think|see)", r"probably", r"i (?:suppose|reckon|believe)", r"do the needful(?: and)?",
    r"do (?:me|us) a (?:(?:quick|small|big|little|huge) )?favou?r(?: and)?",
    r"thanks? ever so(?: much)?", r"(?<=[,;] )my bad(?=[.!?]*$)",
    # "..., sorry im bad at typing": the speaker about themselves at the end, no object (parser._speaker_remark)
    r"(?<=[,;] )(?:sorry,? )?(?:i'm|i am|im|we're|we are) (?:(?!(?:the|a|an|this|that|these|those|my|your)\b)"
    r"[a-z']+ ?){1,5}(?=[.!?]*$)",
    r"if (?:you|u) (?:don't|do not|dont|wouldn't|would not|wouldnt) mind",
    r"if (?:it|that)(?:'s| is|s)? (?:not|n't) (?:any|too much|a) (?:trouble|bother|problem)",
    r"if (?:it|that) isn't (?:any|too much|a) (?:trouble|bother|problem)",
    r"(?:when|whenever|if) you (?:are free|have time|have a moment|have a minute|get the chance)",
    r"i (?:was|am|were)? ?wonder(?:ing)? if you (?:could|can|would|might)", r"(?:would|do) you mind terribly",
    r"if (?:that's|that is|it's|it is|thats|its) (?:ok|okay|alright|all right|fine)",
    r"(?:when|whenever) you (?:have|get) a (?:moment|minute|second|sec)", r"no (?:rush|hurry)",
    r"whenever you(?: are|'re)? (?:can|ready)", r"at your convenience", r"w(?:a|aa)la|vala|wali|wale",
    # "the bowl made of glass": what it is made of is the material word after it
    r"(?:made|crafted|built|carved|cast|moulded|molded|woven|sewn) (?:of|from|out of)(?= [a-z])",
    # "the only banana", "your lone blue plate": uniqueness is the scene's to decide (parser._uniqueness)
    r"(?:(?<=\bthe )|(?<=\bmy )|(?<=\byour )|(?<=\bour )|(?<=\bthat )|(?<=\bthis ))(?:only|lone|sole|solitary)(?= [a-z])",
    r"(?:(?:would|could|will|are) (?:you|u) )?(?:be )?able to", r"(?:would you )?be so good as to",
    r"(?:would you )?be good enough to",
    r"(?:(?:would|could|will) (?:you|u) )?be (?:a (?:dear|love|darling|sweetheart|doll|pal|star|sweetie|gem|treasure|"
    r"honey|babe|champ|good sport)|an angel) and",
    r"my (?:dear|darling|friend)",
    r"if (?:it's|it is|its|it s) (?:no|not too much) (?:trouble|bother)", r"if it isn't too much (?:trouble|bother)",
    r"(?:if|when) you get a chance",
    r"it would (?:be (?:great|nice|lovely|helpful|wonderful|good|ideal)|help) if(?: you could)?",
    r"what i (?:want|need|would like|'d like) is", r"i (?:want|would like|wish) that you",
    r"possibly", r"(?:by )?any chance(?: (?:you|u) (?:could|can))?", r"(?:and )?so (?:does|do)", r"(?:the )?same (?:goes for|for|with)",
    r"(?:do (?:the same(?: thing)?|likewise)|the same(?: thing)?|repeat(?: that| this)?) (?:with|for)"
    r"(?= (?:the|a|an|my|your|this|that|those|these)\b)",
    r"(?:^|(?<=[.;!?]))\s*step\s+(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten)\s*(?=[:.)])",
)
_FILLER_RE = re.compile(r"\b(?:" + "|".join(FILLER_PHRASES) + r")\b")
#: A benchmark scene / episode label opening the text ("LAB_SCENE2:", "[calvin]", "Trial #3:").
_SCENE_LABEL_RE = re.compile(r"^\s*(?:\[[^\]\n]{1,40}\]\s*[:\-]*|[a-z]+(?:_[a-z0-9]+)+\s*(?::|--+|-)"
                             r"|(?:episode|trial|scene|demo|run|sample|task)\s*#?\s*\d+\s*(?:--+|:|-|\.|\)))")
#: People an object is meant for, at the end of a clause ("... for the baby", "... for my son"):
#: a beneficiary, no object of the action.
_PERSONS = ("baby babies kid kids child children toddler son daughter boy girl mom mum mommy mummy mother dad "
            "daddy father grandma grandpa granny nana grandmother grandfather brother sister guest guests customer "
            "customers patient patients doctor surgeon nurse visitor visitors chef teacher student students client "
            "clients friend friends wife husband neighbour neighbor colleague coworker lady gentleman people "
            "everyone everybody team player players coach caller shopper diner diners owner him her them us").split()
_BENEFACTIVE_RE = re.compile(r"\bfor\s+(?:(?:the|my|your|our|his|her|their|this|that)\s+)?(?:"
                             + "|".join(_PERSONS) + r")\b(?=\s*(?:[.,;!?]|$|(?:and|then)\b))")
#: A spoken self-correction: the words of the phrase before the marker are retracted
#: ("pick the red cup, I mean the blue one", "get the mug, sorry, the cup", "grab the red,
#: no, the blue block"); the phrase after it must then be represented.
#: An interjection before the marker ("..., oh I mean ...", "..., ah no, ...") belongs to it;
#: unpunctuated, only markers that cannot be part of a phrase open one ("the fork sorry the
#: spoon", "the blue mug wait no the black one"); the new phrase may be a destination ("on
#: the cart, sorry, on the pallet").
_INTERJECTION = r"(?:(?:ah|oh|uh|um|er|erm|hmm)\s*[,;]?\s+)?"
#: Apologies and pauses that open a self-correction ("the cup, I beg your pardon, the saucer",
#: "the rake, no hang on, the hoe").
_APOLOGY = (r"(?:i\s+)?beg\s+your\s+pardon|pardon(?:\s+me)?|excuse\s+me|(?:no\s+)?(?:hang|hold)\s+on(?:\s+a\s+second)?|"
            r"strike\s+that|disregard\s+that|belay\s+that|cancel\s+that|on\s+second\s+thoughts?|"
            r"let\s+me\s+rephrase|silly\s+me|whoops|no\s+sorry")
_CORRECTION_RE = re.compile(
    r"\b(?:the|a|an|that|this|on(?=\s+(?:left|right)\b))\s+(?P<old>(?:[a-z'-]+\s+){0,7}?[a-z'-]+)"
    r"(?P<marker>(?:\s*[,;.!?\u2014\u2013-]+\s*" + _INTERJECTION
    + r"(?:no(?:\s+wait)?|wait(?:\s+no)?|sorry|i\s+mean|i\s+meant|actually|or\s+rather|well(?=\s*[,;])|"
    r"correction|scratch\s+that|my\s+bad|make\s+that|make\s+it|oops|" + _APOLOGY + r")"
    r"(?:\s*[,;.!?]*\s*(?:no|wait|sorry|actually|make\s+it|i\s+mean|i\s+meant|correction|oops)\b)*|\s+" + _INTERJECTION
    + r"(?:i\s+mean|i\s+meant|or\s+rather|sorry|no\s+wait|wait(?:\s+no)?|no(?=\s+(?:the|a|an)\s)|"
    r"no(?=\s+(?:(?:on|to|at)\s+)?(?:my|your|the)\s+(?:far\s+)?(?:left|right)\b)|(?:uh|um|er|erm|uhm|umm|uhh)(?=\s+(?:the|a|an)\s)|scratch\s+that|oops))"
    r"\s*[,;.!?\u2014\u2013-]*\s*)"
    r"(?P<new>(?:(?:on|in|into|onto|inside|to|under|behind|beside|near|next\s+to)\s+)?(?:the|a|an)(?:\s+[a-z0-9'-]+){1,4}"
    r"|(?:(?:on|to|at)\s+)?(?:my|your|the\s+robot's)\s+(?:left|right|far\s+left|far\s+right)\b"
    r"|(?:first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|last)\b)")

#: A self-correction whose marker closes the new phrase ("fetch the green jug, the white one I mean").
_LATE_CORRECTION_RE = re.compile(
    r"\b(?:the|a|an|that|this)\s+(?P<old>(?:[a-z'-]+\s+){0,7}?[a-z'-]+)\s*[,;]\s*"
    r"(?P<new>(?:(?:on|in|into|onto|inside|to|under|behind|beside|near|next\s+to)\s+)?(?:the|a|an)(?:\s+[a-z0-9'-]+){1,4}?)"
    r"(?P<marker>\s*,?\s+(?:i\s+mean|i\s+meant|sorry|or\s+rather))(?=\s*[.!?]*\s*$)")
#: A bare object called for and corrected, as the whole instruction ("Spatula. No, ladle.",
#: "Clamp, sorry, retractor"): the first object is retracted.
#: A phrase said alone at the start of a sentence, retracted by a marker clause before the action
#: with its own object ("the left cup, sorry, take the right cup"; parser._self_corrections): the
#: phrase's words are retracted (only when the new clause opens with a verb: :func:`_retract_fronted`).
_FRONTED_CORRECTION_RE = re.compile(
    r"(?:^|(?<=[.;!?]\s))\s*(?:(?:the|a|an|that|this)\s+)?(?P<old>[a-z'-]+(?:\s+[a-z'-]+){0,3})"
    r"(?P<marker>\s*[,;]\s*(?:no(?:\s+wait)?|wait(?:\s+no)?|sorry|i\s+mean|actually|oops|my\s+bad|correction)\s*[,;]\s*)"
    r"(?P<new>[a-z'-]+\s+(?:(?:me|us)\s+)?(?:the|a|an|that|this|my|your)\b(?:\s+[a-z0-9'-]+){1,4})")
_CALL_CORRECTION_RE = re.compile(
    r"^\s*(?P<old>[a-z'-]+(?:\s+[a-z'-]+){0,2}?)"
    r"(?P<marker>\s*[.,;!?]+\s*(?:no|sorry|i\s+mean|correction|wait|scratch\s+that|make\s+that|actually)\b\s*[,;.!?]*\s*"
    r"|\s+(?:(?:sorry|no\s+wait)\s+)?(?:i\s+mean|i\s+meant|sorry|no\s+wait)\s+)"
    r"(?P<new>[a-z'-]+(?:\s+[a-z'-]+){0,3})(?=\s*[.!?]*\s*$)")
#: A ranked phrase said first and corrected by another rank ("fourth jar from the right, sorry, the
#: fifth", "second bowl from the left, actually make it the third"): the first rank is retracted.
_ORDINALS_RX = r"(?:first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|last|\d+(?:st|nd|rd|th))"
_RANK_CORRECTION_RE = re.compile(
    r"^\s*(?:the\s+)?(?P<old>" + _ORDINALS_RX + r"(?:\s+[a-z'-]+){0,5}?)"
    r"(?P<marker>\s*[,;]\s*(?:no(?:\s+wait)?|wait|sorry|actually|i\s+mean|i\s+meant)(?:\s*,)?\s*(?:make\s+it\s+)?)"
    r"(?P<new>(?:the\s+)?" + _ORDINALS_RX + r"\b(?:\s+[a-z'-]+){0,3})(?=\s*[.!?]*\s*$)")

#: Single words that carry no referent information: determiners, prepositions,
#: auxiliaries, conjunctions, pronoun subjects, generic heads, particles, politeness,
#: fillers and manner words.
STOP_WORDS = frozenset("""
a an the this that these those some any each its their his her our
of to from at with by in on into onto for as about up down out off away over across around
and or nor so yet if when while because then afterwards afterward finally also too again next
is are was were be been being am do does did done has have had will would shall should can
could may might must need needs want wants like would let lets
i we he she they who what which where there here whose whom
one ones thing things object objects item items stuff piece whichever whatever anything something thingy thingie
thingamajig thingamabob whatsit doodad doohickey whatchamacallit
yeah yep yup sure alright wait somewhere anywhere subsequently currently presently later meanwhile after own
thats whats theres heres its gonna gotta wanna ish
please kindly thanks thank cheers pls plz sorry hey hi hello yo okay ok alright
carefully gently slowly quickly fast quick softly firmly properly neatly safely now just
simply really very actually basically well um uh erm hmm umm ummm uhh uhm ehm er hm mmm oh ah dear darling sweetie sweetheart buddy mate pal maybe perhaps please also
most more s m re ll ve d t
located sits sit lying lies resting rests situated positioned found seen see looking
is isn placed kept
directly immediately slightly exactly
teh hte adn taht thsi wiht jsut yuo fomr inot
hai dozo arigato arigatou domo onegai onegaishimasu sumimasen gracias merci danke bitte grazie prego
""".split())

#: Words of a scene description "there are (like) four glasses here" that state no request.
_SET_WORDS_OF_SCENE = frozenset("two three four five six seven eight nine ten several few couple bunch lot lots "
                                "many some here there".split())

#: Word -> meaning keys it may express. ``*`` keys are meta keys (see the module doc).
_TABLE: dict[str, tuple[str, ...]] = {}


def _add(words: str, *keys: str) -> None:
    for w in words.split():
        _TABLE[w] = tuple(dict.fromkeys(_TABLE.get(w, ()) + keys))


# relations and anchor-free constraints
_add("near nearby close closer nearer", "rel:near", "rel:next_to", "rel:closest_to", "af:frontmost")
_add("beside besides adjacent alongside neighbouring neighboring next touching touches touch contact", "rel:next_to",
     "rel:near")
_add("closest nearest", "rel:closest_to", "af:frontmost")
_add("farthest furthest", "rel:farthest_from", "af:backmost")
_add("far farther further distant", "rel:farthest_from", "af:backmost", "anydir")
_add("atop upon above on-top-of", "rel:on", "rel:behind", "anyregion")
_add("middle-set", "af:middle", "af:center")  # "between the other two" (content_words)
_add("edge-extreme", "anyaf")  # "nearest the left edge", "farthest from the front side" (content_words)
_add("held-noun", "ref:held")  # "the grasped beaker" (content_words)
_add("top", "anyregion", "af:backmost", "region:back")
_add("inside within", "rel:in")
_add("toward towards", "rel:near", "anyregion", "anydir")  # "towards the back of the counter"
_add("under underneath below beneath bottom", "rel:under", "af:frontmost")
_add("between among amid amidst", "rel:between", "af:middle")
_add("among amongst", "anyaf")  # "the largest cup among the blue ones": the set a superlative ranks
_add("left", "rel:left_of", "af:leftmost", "region:left", "region:front_left", "region:back_left")
_add("leftmost", "af:leftmost")
_add("right", "rel:right_of", "af:rightmost", "region:right", "region:front_right", "region:back_right")
_add("rightmost", "af:rightmost")
_add("front ahead before", "rel:in_front_of", "af:frontmost", "region:front", "region:front_left",
     "region:front_right")
_add("frontmost foremost", "af:frontmost")
_add("behind back rear beyond", "rel:behind", "af:backmost", "region:back", "region:back_left",
     "region:back_right")
_add("backmost rearmost hindmost", "af:backmost")
_add("middle mid center centre central", "af:middle", "af:center", "region:center", "rel:between")
_add("side sides edge end hand", "anydir", "anyregion", "anycue")
_add("half part area section portion region quadrant zone", "anyregion")
_add("corner", "region:front_left", "region:front_right", "region:back_left", "region:back_right")
_add("bigger larger greater", "rel:larger_than", "af:largest")
_add("biggest largest greatest", "af:largest")
_add("smaller littler lesser", "rel:smaller_than", "af:smallest")
_add("smallest littlest tiniest", "af:smallest")
_add("taller higher", "rel:taller_than", "af:tallest")
_add("tallest highest", "af:tallest")
_add("shorter lower", "rel:shorter_than", "af:shortest")
_add("shortest lowest", "af:shortest")
_add("color colour colored coloured", "color:*")
_add("than", "rel:larger_than", "rel:smaller_than", "rel:taller_than", "rel:shorter_than", "neg")
# ranks
_add("first 1st", "af:first", "anyaf", "rel:closest_to", "rel:farthest_from")
_add("last final", "af:last", "anyaf")
_add("penultimate antepenultimate", "af:last", "anyaf", "rank:2", "rank:3")
for _k, _ws in {2: "second 2nd", 3: "third 3rd", 4: "fourth 4th", 5: "fifth 5th", 6: "sixth 6th",
                7: "seventh 7th", 8: "eighth 8th", 9: "ninth 9th", 10: "tenth 10th"}.items():
    _add(_ws, f"rank:{_k}")
# negation / exclusion / other
_add("not no never neither except excluding but without rather instead exception excepting apart aside besides", "neg")
_add("but however whereas", "anyconflict")  # "on my left side but for you the left": contrasted cues
_add("same", "multi", "ref:destination")
_add("other another else different", "other", "neg")
# counts
_add("both pair couple", "count:2", "multi")
_add("all every each everything", "count:all", "anycount")
for _k, _ws in {2: "two 2", 3: "three 3", 4: "four 4", 5: "five 5", 6: "six 6"}.items():
    _add(_ws, f"count:{_k}", "rel:between", "af:largest", "af:smallest", "af:tallest", "af:shortest", "anyaf")
# refs
_add("it them they him", "ref:held", "ref:destination", "multi", "act:pick", "act:place")
_add("got have", "ref:held")
_add("held holding hold grasped grasping gripped gripping gripper carrying carried grabbed picked "
     "hand hands", "ref:held")
# frame cues
_add("robot robots robotic your yours you", "cue:robot")
_add("me", "act:pick", "act:place")
_add("my me mine user human person operator our us myself", "cue:user")
_add("standing", "cue:user", "cue:robot", "anyrel")
_add("camera cameras image picture photo screen photograph display footage monitor", "cue:camera")
_add("view perspective viewpoint point standpoint vantage angle eyes pov frame reference using stand stands sees "
     "sitting seated", "anycue", "anyrel")
_add("viewed viewing seen", "anycue")
_add("number counting counted starting beginning numbering", "anyaf", "anycount")
_add("likewise similarly", "ref:destination", "multi")
# regions and surfaces
_add("table tabletop counter countertop desk surface workspace worktop work workbench bench worktable bar island",
     "w:table",
     "anyregion", "anydir",
     "af:center", "af:middle")
# actions (base forms; inflections are derived in _verb_base)
_PICK_VERBS = ("pick grab take lift get fetch bring hand grasp grip retrieve collect seize obtain snatch walk come "
               "gather fish "
               "slide toss throw chuck "  # handed to someone: "slide the coaster to the guest"
               "head "
               "remove raise hold give pass go find choose select reach deposit pull pluck nab snag yank extract "
               "scoop clutch grasp procure secure acquire catch snatch navigate proceed travel drive approach "
               "carry locate")
_PLACE_VERBS = ("put place set drop move stack slide lay position deposit insert transfer return relocate take walk "
                "shift leave pop stick toss throw rest store keep load bring give hand go tuck plonk chuck hang perch "
                "nest stow stash slot park dump plop lower settle arrange transport reposition replace center centre "
                "release pile drag deposit get carry belong fit end-up shelve file slip hook pack deliver bung "
                "lift")  # ("lift the jar onto the shelf": a place)
_add(_PICK_VERBS, "act:pick")
_add(_PLACE_VERBS, "act:place")
#: Phrases that state the user's viewpoint without a cue word of their own.
_USER_VIEW_RE = re.compile(r"\b(?:as i see it|the way i see it|(?:from )?where i(?:'m| am)? (?:stand|standing|sit|"
                           r"sitting|am)|from where i (?:stand|sit|am)|as seen by me|as i look at it)\b")
_add("as-i-see-it", "cue:user")

#: Negation words whose scope is the words right after them: before a reported span ("not the
#: rusty one" -> ``rusty``, "isn't cracked", "except the dented ones") they go with it (the
#: primitive carries the span, so it never executes on it).
_SCOPING_NEGATIONS = frozenset(("not", "no", "never", "except", "excluding", "but", "without", "besides"))

#: Words counted (the k-th occurrence needs k supplying phrases / constraints).
COUNTED_CLASSES = ("color", "size", "material", "rank", "neg")

_IRREGULAR_VERBS = {"took": "take", "taken": "take", "got": "get", "gotten": "get", "brought": "bring",
                    "gave": "give", "given": "give", "held": "hold", "set": "set", "put": "put", "laid": "lay",
                    "left": "left", "found": "find", "chose": "choose", "threw": "throw", "thrown": "throw",
                    "kept": "keep", "went": "go"}


# ----------------------------------------------------------------------------------------
# Reports
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class CoverageReport:
    """Result of :func:`check`. ``lost``: (word, start, end) content words neither
    represented nor reported; ``bad_spans``: (span text, start, end, reason) for spans
    that do not match the instruction; ``words``: every content word examined;
    ``classes``: a class name per lost word (``negation``, ``rank``, ``attribute``,
    ``relation``, ``action``, ``frame``, ``count``, ``ref``, ``region``, ``word``)."""

    instruction: str
    lost: tuple[tuple[str, int, int], ...] = ()
    bad_spans: tuple[tuple[str, int, int, str], ...] = ()
    words: tuple[tuple[str, int, int], ...] = ()
    classes: tuple[str, ...] = ()
    #: True when the program is an error (no primitives): nothing executes, so no word is
    #: required; ``lost`` is then empty and only the spans are checked.
    error: bool = False

    @property
    def ok(self) -> bool:
        return not self.lost and not self.bad_spans

    def describe(self) -> str:
        if self.ok:
            return "ok"
        parts = [f"lost {w!r} at {s}-{e} ({c})" for (w, s, e), c in zip(self.lost, self.classes)]
        parts += [f"bad span {t!r} {s}-{e}: {r}" for t, s, e, r in self.bad_spans]
        return "; ".join(parts)


@dataclass(frozen=True)
class CorpusCoverage:
    """Summary over many instructions (:func:`check_corpus`): ``n`` instructions, ``n_lost``
    of them losing at least one word (or having a bad span), ``n_error`` error programs (not
    checked for words), ``by_class`` / ``by_word`` counts of lost words, ``failures`` =
    (id, report) of every failing instruction."""

    n: int
    n_lost: int
    n_error: int = 0
    by_class: Mapping[str, int] = field(default_factory=dict)
    by_word: Mapping[str, int] = field(default_factory=dict)
    failures: tuple[tuple[str, CoverageReport], ...] = ()

    @property
    def rate_lost(self) -> float:
        return self.n_lost / self.n if self.n else 0.0

    def to_json(self) -> dict[str, Any]:
        return {"n": self.n, "n_lost": self.n_lost, "n_error": self.n_error, "rate_lost": round(self.rate_lost, 4),
                "by_class": dict(self.by_class), "by_word": dict(self.by_word),
                "failures": [{"id": i, "instruction": r.instruction, "lost": [list(x) for x in r.lost],
                              "bad_spans": [list(x) for x in r.bad_spans]} for i, r in self.failures]}


# ----------------------------------------------------------------------------------------
# Tokens
# ----------------------------------------------------------------------------------------

_TOKEN_RE = re.compile(r"[a-z]+|\d+(?:st|nd|rd|th)?")


# ----------------------------------------------------------------------------------------
# Spoken discourse (asides, restarts, broken clefts): read as fillers, independently of the
# parser's tag-level pass (its own word lists and rules over the text)
# ----------------------------------------------------------------------------------------

_SEGMENT_RE = re.compile(r"[^,;.!?:]+")
_DISCOURSE_WORD_RE = re.compile(r"[a-z]+(?:'[a-z]+)?")
_LEADING = frozenset("so and but well yeah yes yep okay ok alright um uh erm hmm oh ah right now".split())
_ASKING = frozenset("want wants need needs like love wish require mean meant 'd would".split())
_DEFINITES = frozenset("the this that these those my your our his her their its".split())
_AUX = frozenset("is was were are am do did does 's has had".split())
_MODALS = frozenset("might may will would can could should must".split())
_PERSON_SUBJECTS = frozenset("kids kid children child baby son daughter husband wife partner boyfriend girlfriend mom "
                             "mum dad mother father brother sister boss neighbour neighbor roommate flatmate".split())
#: "I was hoping you could ...", "I'm wondering if you can ...": a request frame before "you".
_HOPING_RE = re.compile(r"\b(?:i|we)(?:'m|'re|\s+am|\s+are|\s+was|\s+were)?(?:\s+(?:just|really))?\s+"
                        r"(?:hoping|wondering|thinking)(?:\s+(?:that|if))?(?=\s+you\b)")
#: "you see those jars, ...", "can you see the cups": an existential introduction of the set.
_YOU_SEE_RE = re.compile(r"(?:^|(?<=[,.;!?]\s))\s*(?:(?:so|okay|ok|um|uh)\s+)*(?:do\s+|can\s+)?you\s+(?:can\s+)?see\b"
                         r"(?=\s+(?:those|these|the|all|that)\b)")
_JUDGING = frozenset("weird odd strange unusual silly funny tricky easy simple quick hard difficult tough crazy busy "
                     "mad rough dumb stupid random bizarre awkward".split())
_TIMING = frozenset("been going gonna sound sounds seem seems sounded seemed".split())
_FORMULAS = frozenset("ask worry mind laugh judge panic fret".split())
_ART = frozenset(("the", "a", "an"))
_REQUEST_OPENERS = frozenset("could can would will please".split())
_ACTION_VERBS = frozenset((_PICK_VERBS + " " + _PLACE_VERBS).split())


def _seg_words(text: str, a: int, b: int) -> list[tuple[str, int, int]]:
    return [(m.group(0), a + m.start(), a + m.end()) for m in _DISCOURSE_WORD_RE.finditer(text[a:b])]


def _naming(words: list[str], lex: Lexicon, *, speaker: bool = False) -> bool:
    """A word of ``words`` names an object, an attribute or a constraint: a category word, a
    word of a meaning class (colour, side, rank, count, relation...), a word after a definite
    determiner that is not a pronoun subject ("that's", "this is"), "the one" / "that one"."""
    det = None
    for k, w in enumerate(words):
        nxt = words[k + 1] if k + 1 < len(words) else ""
        if w in STOP_WORDS and w not in _DEFINITES and w not in ("one",):
            continue
        if w in _DEFINITES:
            det = None if nxt in _AUX or nxt in _MODALS or nxt.startswith("'") or (
                w in ("this", "that") and nxt.endswith("s") and "VERB" in _word_pos(nxt)) else w
            continue  # ("this makes sense": a pronoun subject)
        if w == "right" and k and words[k - 1] in ("is", "was", "be", "it's", "that's"):
            continue  # "I hope this is right": correct, no side
        if w == "one":
            if det is not None and not (k and words[k - 1] == "which"):
                return True
            continue
        if w.endswith("'s") or w.endswith("'re") or w.endswith("'m") or w.endswith("'ve") \
                or w in ("you", "me", "us", "him", "her", "them", "it", "i", "we"):
            continue  # a person or a pronoun ("sorry to bother you"): no object
        cls = word_keys(w, lex)[1]
        if speaker and cls == "negation":
            continue  # "I never remember which is which": the speaker's own habit
        if cls == "relation" and k + 1 == len(words) and w not in ("left", "right", "front", "back", "middle"):
            continue  # "I've done this before": no object after it, no relation
        if cls not in ("word", "action") or lex.category_words.get(w) or lex.category_words.get(lex.singular(w)):
            return True
        if det is not None and not w.endswith(("ly", "wards")) and ("NOUN" in _word_pos(w) or not _word_pos(w)):
            return True  # "the coupe" (not "this before": an adverb)
    return False


@lru_cache(maxsize=4096)
def _word_pos(w: str) -> frozenset[str]:
    """The parts of speech English has for ``w`` (:func:`lexicon.english_pos`; empty for a non-word)."""
    return english_pos(w)


def _aside_words(words: list[str], lex: Lexicon) -> bool:
    """The coverage reading of an aside: a clause that names nothing and asks for nothing."""
    j = 0
    while j < len(words) and (words[j] in _LEADING or (len(words[j]) > 4 and words[j].endswith("ly"))):
        j += 1
    ws = words[j:]
    if not ws or (ws[0] == "right" and j == 0):
        return False
    first, rest = ws[0], ws[1:]
    hedged = first in ("i'm", "i", "not") and len(ws) > 2 and " ".join(ws[:4]).startswith(
        ("i'm not sure", "i am not sure", "i don't know", "i do not know", "not sure", "i'm not really sure"))
    if hedged:  # "I'm not sure how this works, ...": a hedge of the speaker with its clause
        return not any(w in _ASKING for w in ws) and not _naming(ws, lex, speaker=True)
    if first in ("i", "we", "i'm", "we're", "i've", "we've", "i'd", "i'll", "we'll"):
        if any(w in _ASKING or w.endswith("'d") for w in ws):
            return False  # "I want ...", "I'd like ...": a request
        return bool(rest) and not _naming(rest, lex, speaker=True)
    if first in ("where", "what", "how") and rest == ["else"]:
        return True  # "hmm, what else, ..."
    if first in ("the", "my", "our", "your") and rest and rest[0] in _PERSON_SUBJECTS and len(rest) > 1:
        # "the kids made a mess": what someone else did, no object
        return not any(w in _ASKING for w in rest) and not _naming(rest[1:], lex, speaker=True)
    if first in ("what", "what's") and ws[-2:] in (["the", "word"], ["the", "name"]) and len(ws) <= 4:
        return True  # "what's the word"
    if _naming(ws, lex):
        return False
    if first in ("it", "it's", "this", "that", "that's", "this's") and (
            first.endswith("'s") or (rest and rest[0] in _AUX | _MODALS)):
        return any(w in _TIMING or w in _JUDGING for w in rest)
    if first in ("where", "what", "how", "what's", "where's") and rest:
        r = rest if "'" not in first else ["is"] + rest
        return len(r) >= 2 and r[0] in _AUX and (r[1] in ("i", "we", "it", "you", "i'm") or (
            r[1] == "the" and len(r) > 2 and r[2] in ("word", "name")))
    if first == "nothing":
        return True
    if first == "sorry" and rest[:1] == ["to"]:
        return True
    if first in ("don't", "dont", "do") and (rest[:1] in (["not"], ["never"]) and rest[1:2] and rest[1] in _FORMULAS
                                            or first != "do" and rest[:1] and rest[0] in _FORMULAS):
        return True
    return False


def _mask_discourse(text: str, lex: Lexicon | None = None) -> str:
    """Blank the spoken-discourse words of ``text`` (same length): the first copy of a
    restarted request ("could you, um, could you pass ..."; "put it, put it next to ...";
    a lone article: "the, uh, the plate"), asides that name nothing and ask nothing ("I was
    thinking", "it's been a long day", "where was I", "nothing fancy", "sorry to bother you",
    "don't ask me why") with a "but" opening the clause after one, a lone "right" after an
    interjection ("oh right"), and the "what ... is" of a wh-cleft an aside interrupts."""
    lex = lex or load_lexicon()
    chars = list(text)

    def blank(a: int, b: int) -> None:
        for x in range(a, b):
            chars[x] = " "
    for rx in (_HOPING_RE, _YOU_SEE_RE):
        for m in rx.finditer(text):
            blank(m.start(), m.end())
    segs = [(m.start(), m.end()) for m in _SEGMENT_RE.finditer(text) if m.group(0).strip()]
    words = [_seg_words(text, a, b) for a, b in segs]
    for s in range(len(segs)):
        t = s + 1
        if t < len(segs) and all(w in ("um", "uh", "erm", "er", "uhm", "umm", "hmm") for w, _, _ in words[t]):
            t += 1
        if t >= len(segs):
            continue
        wa, wb = [w for w, _, _ in words[s]], [w for w, _, _ in words[t]]
        for k in range(min(len(wa), len(wb) - 1), 0, -1):
            if wa[-k:] != wb[:k]:
                continue
            head = wa[-k]
            if (k == 1 and head in _ART) or head in _REQUEST_OPENERS or head in ("i", "we") \
                    or head in _ACTION_VERBS:
                blank(words[s][-k][1], words[t][0][1])
                break
    aside_before = False
    for s, ws in enumerate(words):
        plain = [w for w, _, _ in ws]
        was_aside, aside_before = aside_before, False
        if plain == ["right"] and s and (was_aside or text[segs[s][1]:segs[s][1] + 1] == "?"):
            blank(ws[0][1], ws[0][2])  # "where was I, right, ...", "..., right?": no side
            continue
        but = plain.index("but") if "but" in plain[1:] else 0
        if but and _aside_words(plain[:but], lex) and any(w in _ACTION_VERBS or w in ("goes", "go") for w in plain[but:]):
            blank(ws[0][1], ws[but][2])  # "this is kinda hard to explain but the mug goes ..."
            continue
        if plain and _aside_words(plain, lex) and len(segs) > 1:
            aside_before = True
            blank(ws[0][1], ws[-1][2])
            if s + 1 < len(words):
                nxt = [x for x in words[s + 1] if x[0] not in ("um", "uh", "so", "okay", "ok")]
                if nxt and nxt[0][0] == "but":
                    blank(nxt[0][1], nxt[0][2])
        elif len(plain) >= 2 and plain[-1] == "right" and all(w in _LEADING for w in plain[:-1]) and s:
            blank(ws[-1][1], ws[-1][2])
        elif plain and s and all(w in _LEADING and w != "right" for w in plain):
            blank(ws[0][1], ws[-1][2])  # "..., yes, the ladle": a word search settling
    for s in range(len(words) - 1):
        said = [w for w, _, _ in words[s]]
        if len(said) >= 3 and said[-3] == "what" and said[-2] in ("i", "we") and said[-1] in ("need", "want", "like"):
            t = s + 1
            while t < len(words) and _aside_filler(words[t]):
                t += 1
            if t > s + 1 and t < len(words) and words[t] and words[t][0][0] in ("is", "was"):
                blank(words[s][-3][1], words[s][-3][2])
                blank(words[t][0][1], words[t][0][2])
    return "".join(chars)


def _aside_filler(ws: list[tuple[str, int, int]]) -> bool:
    """A segment that is all filler once masked (an interrupting "if you don't mind")."""
    return not any(w.strip() for w in _FILLER_RE.sub(" ", " ".join(w for w, _, _ in ws)).split())


def content_words(instruction: str) -> list[tuple[str, int, int]]:
    """(word, start, end) of the content words of ``instruction`` (lower case; offsets
    into the original text). ``n't`` yields the word ``not`` at its own offsets."""
    text = _fold(instruction)
    text = _SCENE_LABEL_RE.sub(lambda m: " " * len(m.group(0)), text)  # "LAB_3:", "Episode 4 --": formatting
    cues = [(m.start(), m.end()) for m in _USER_VIEW_RE.finditer(text)]
    text_c = _RANK_CORRECTION_RE.sub(_retract, text)  # "fourth jar from the right, sorry, the fifth"
    text_c = _CORRECTION_RE.sub(_retract, text_c)  # "the red cup, I mean the blue one": "red" is withdrawn
    text_c = _CALL_CORRECTION_RE.sub(_retract_call, text_c)  # "Spatula. No, ladle.": a called object, corrected
    text_c = _LATE_CORRECTION_RE.sub(_retract, text_c)  # "the green jug, the white one I mean"
    text_c = _FRONTED_CORRECTION_RE.sub(_retract_fronted, text_c)  # "the big jar, sorry, grab the small one"
    text_c = _REDO_RE.sub(_retract_redo, text_c)  # "take the cup to the sink, sorry, put it on the tray"
    text_c = _mask_discourse(text_c)  # asides, restarts, broken clefts: spoken discourse, no content
    masked = _USER_VIEW_RE.sub(lambda m: " " * len(m.group(0)), text_c)
    masked = _FILLER_RE.sub(lambda m: " " * len(m.group(0)), masked)
    masked = _SPOKEN_MARK_RE.sub(lambda m: " " * len(m.group(0)), masked)
    masked = _CHAT_SIGNOFF_RE.sub(lambda m: " " * len(m.group(0)), masked)
    masked = _PARTITIVE_N_RE.sub(lambda m: m.group(1) + " " * len(m.group(2)), masked)
    masked = _BENEFACTIVE_RE.sub(lambda m: " " * len(m.group(0)), masked)
    masked = _RECIPIENT_RE.sub(_blank_recipient, masked)
    masked = _mask_edges(masked)
    out: list[tuple[str, int, int]] = [("as-i-see-it", s, e) for s, e in cues]
    skip_next = False
    for m in _TOKEN_RE.finditer(masked):
        w, s, e = m.group(0), m.start(), m.end()
        if w == "t" and s >= 2 and text[s - 1] == "'" and text[s - 2] == "n":  # is|n't
            out.append(("not", s - 2, e))
            continue
        if w.endswith("n") and text[e:e + 2] == "'t":
            continue  # the auxiliary of "isn't", "can't", "won't" (its "t" yields "not")
        if w == "cannot":
            out.append(("not", s + 3, e))
            continue
        if w == "2" and re.search(r"[a-z]\s+$", masked[:s]) and not re.search(
                r"\b(?:the|a|an|these|those|my|your|all|both|of|and|or|\d+)\s+$", masked[max(0, s - 8):s]) \
                and re.match(r"\s+(?!from\b|of\b|and\b|or\b)[a-z]", masked[e:]):
            continue  # chat "cup 2 sink": "to" (a count comes before its noun)
        if w in _CHAT:
            w = _CHAT[w]
            if w == "not":
                out.append((w, s, e))
                continue
        if w in STOP_WORDS or _stop_typo(w):
            continue
        after = masked[e:]
        if w in ("mine", "yours", "ours", "his", "hers", "theirs") and re.match(r"\s*[,;.]", after) \
                and re.search(r"(?<!that )(?<!which )(?<!that's )\b(?:is|are)\s+$", masked[max(0, s - 12):s]) \
                and any(_is_verb(x) for x in re.findall(r"[a-z]+", after)):
            continue  # "the red scarf is mine, pass it over": a remark, then the command
        if w in ("my", "your", "our") and re.match(r"\s+(?!(?:own|left|right|front|back|rear|side|view|perspective|"
                                                  r"point|pov|eyes|angle|frame|standpoint|vantage|position|end|"
                                                  r"hand|gripper|grip|grasp|far|very|extreme)\b)[a-z]", after) \
                and not re.search(r"\b(?:the|a|an)\s+[a-z]+\s+$", masked[max(0, s - 30):s]):
            continue  # "set my mug down": an owner, which no scene states ("your left cup" is a viewpoint)
        if w == "right" and re.match(r"\s+(?:next|behind|beside|by|on|under|above|over|near|between|against|up|"
                                     r"there|here|away|now|in\s+front|at)\b", after):
            continue  # "right next to": an intensifier
        if w in ("first", "firstly") and (re.match(r"\s*,", after) or _is_verb(_next_word(after))
                                          or (re.match(r"\s+(?:the|a|an)\b", after)
                                              and not masked[:s].strip(" ,.;:!?"))):
            continue  # "First take the lemon, then ...", "first the cup, then ...": a sequence marker
        if w in ("farthest", "furthest", "far", "farther", "further", "extreme", "very") and re.match(
                r"\s+(?:(?:to|on|at|towards?)\s+)?(?:the\s+|my\s+|your\s+)?(?:left|right|front|back)\b", after):
            continue  # "farthest to the left", "the far left": the side word carries it
        if w == "top" and re.search(r"\b(?:on|onto|at)\s+(?:the\s+)?$", masked[max(0, s - 10):s]) and (
                re.match(r"\s+of\b", after) or _is_verb(_next_word(re.sub(r"^\s*(?:please|pls|plz|kindly)\b", "", after)))):
            # ("it plate on top put": a postposition before a final verb, "on top" of the word before)
            out.append(("on-top-of", s, e))
            continue
        if re.search(r"(?:^|[,.;!?]\s*)(?:so\s+|um\s+|uh\s+|ok\s+|okay\s+|well\s+)?there(?:'s|\s+is|\s+are|s)\s+"
                     r"(?:(?:like|about|some|maybe|roughly|a\s+bunch\s+of|a\s+few|a\s+couple\s+of|a\s+lot\s+of|lots\s+of|"
                     r"several|many|[a-z]+)\s+){0,3}$", masked[max(0, s - 48):s]) and w in _SET_WORDS_OF_SCENE:
            continue  # "there are like four glasses, ...": the scene described (parser._existential)
        if re.search(r"\b(?:the|that)\s+(?:grasped|held|gripped)\s+$", masked[max(0, s - 16):s]) or re.search(
                r"(?:^|[,.;!?]\s*)(?:(?:so|ok|okay|right|now|um|uh)\s+)*you(?:'ve|'re|\s+have|\s+are)?\s+"
                r"(?:got|holding|carrying|gripping|have)\s+(?:the|a|an|this|that|your)\s+(?:[a-z'-]+\s+){0,3}$",
                masked[max(0, s - 80):s]):
            # ("you've got the red block now, put it ...": the held object, said as what the robot holds)
            out.append(("held-noun", s, e))  # "the grasped block": the held object said with its noun
            continue
        if w in ("closest", "nearest", "farthest", "furthest") and re.match(
                r"\s+(?:(?:to|from)\s+)?(?:the\s+)?(?:left|right|front|back)(?:\s+(?:side|edge|end))?\b", after):
            out.append(("edge-extreme", s, e))  # "the cup nearest the left edge": that side's extreme (PA3)
            continue
        if w == "only" and re.match(r"\s*(?:[.!?,;]|$)", after) and re.search(r"[a-z]\s+$", masked[max(0, s - 3):s]):
            continue  # "give me the marker only": just that object (the program names it)
        if w in ("other", "others", "rest") and re.search(r"\bbetween\s+(?:the\s+)?$", masked[max(0, s - 14):s]) \
                and (w != "other" or re.match(r"\s+(?:two|2|ones?)\b", after)):
            out.append(("middle-set", s, e))  # "the one between the other two": the middle of them
            continue
        if w == "all" and re.search(r"\bof\s+(?:them|these|those|the\s+\w+)\s+$", masked[max(0, s - 24):s]):
            continue  # "the biggest of them all": the set a superlative ranks, not a count
        if w in ("exact", "dead", "smack", "true", "very") and re.match(r"\s+(?:middle|center|centre)\b", after):
            continue  # "in the exact middle": the middle itself
        if w in ("right", "smack", "dead", "exactly", "bang", "slap") and re.match(
                r"\s+(?:in|at)\s+(?:the\s+)?(?:very\s+|exact\s+)?(?:middle|center|centre)\b", after):
            continue  # "smack in the middle of the tray": an intensifier, no side
        if w == "but" and re.match(r"\s+one\b", after) and re.search(r"\blast\s+$", masked[max(0, s - 8):s]):
            continue  # "the last but one": an ordinal
        if w == "right" and not masked[:s].strip() and re.match(r"\s*,", after):
            continue  # "right, so, could you grab ...": a discourse marker at the start
        if w in ("all", "both") and re.search(r"\b(?:put|place|set|drop|move|lay|stack|leave|toss)\s+$",
                                             masked[max(0, s - 10):s]) and re.match(
                r"\s+(?:in|on|into|onto|to|inside|next|beside|near|by|under|behind)\b", after):
            out.append(("them", s, e))  # "... and then put both on the plate": the objects just named
            continue
        if w in ("near", "far", "other") and re.search(r"\bthe\s+$", masked[max(0, s - 5):s]) \
                and re.match(r"\s+(?:side|end|edge)\b", after):
            out.append(("front" if w == "near" else "behind", s, e))  # "on the near / far / other side of"
            continue
        if w in ("little", "bit") and re.search(r"\ba\s+(?:little\s+)?$", masked[max(0, s - 10):s]) and re.match(
                r"\s+(?:bit\s+)?(?:more\s+)?(?:to|toward|towards|closer|nearer|further|farther|left|right|behind|"
                r"in|on|above|below|under|next|away|forward|back)\b", after):
            continue  # "a little to the left", "a bit closer to": a degree of the relation, no size
        if w == "right" and re.search(r"\b(?:my|your|ur|our|robot's|robots|the\s+robot's)\s+left\s+and\s+$",
                                      masked[max(0, s - 24):s]):
            continue  # "using your left and right": the viewpoint's own words (its cue carries them)
        if w == "not" and re.match(r"\s+(?:mine|yours|ours)\b", after) and re.search(
                r"\b(?:my|your|ur|our|mine|yours|robot's|camera's|view|perspective|side|point of view)\W*$",
                masked[max(0, s - 40):s]):
            skip_next = True  # "from your view, not mine": the stated viewpoint, restated
            continue
        if skip_next and w in ("mine", "yours", "ours"):
            skip_next = False
            continue
        skip_next = False
        if w == "instead" and not re.match(r"\s+of\b", after):
            continue  # "...; instead, retrieve the mug": a discourse marker ("instead of" excludes)
        if w == "but" and re.match(r"\s+(?:not|never)\b", after):
            continue  # "but not the one on the plate": one negation
        if w in ("you", "u", "robot") and re.match(
                r"\s+(?:should|must|can|could|will|would|need|needs|have|has|shall|may|might|are going|is going|"
                r"gotta|wanna|please)\b", after):
            continue  # the addressee as subject: "you should put ...", "the robot should place ..."
        if w in ("you", "u") and _is_verb(_next_word(after)) and not re.match(
                r"\s+(?:hold|holding|held|have|got|grasped|grabbed|picked|carry|carrying)\b", after):
            continue  # "you put it inside the bowl" (but "the one you are holding" is a ref)
        if w == "next" and not re.match(r"\s+to\b", masked[e:]):
            continue  # "next, pick ..." is a sequence marker; "next to" is a relation
        if w == "back" and re.match(r"\s+(?:(?:down|up|over)\s+)?(?:on|in|into|onto|to)\b", masked[e:]) and \
                not re.match(r"\s+(?:of|side|corner|left|right|half|row|edge|end)\b", masked[e:]):
            continue  # "put it back on the plate": a particle
        if w == "back" and re.match(r"\s*(?:[.,;!?]|$|(?:and|then)\b)", after) and not re.search(
                r"\b(?:the|a|my|your|its|their|far)\s+$", masked[max(0, s - 8):s]):
            continue  # "put it back": a particle
        if w in ("end", "ends", "ended", "ending") and re.match(r"\s+up\b", after):
            out.append(("end-up", s, e))  # "the pears should end up in the crate": the place itself
            continue
        if w in ("standing", "sitting", "stands", "sits", "stand", "sit") and not re.search(
                r"\b(?:i|i'm|i am|we|we're|we are|you|you're|you are|u)\s*$", masked[max(0, s - 12):s]):
            continue  # "the bottle standing next to the cup": a relation marker
        out.append((w, s, e))
    out.sort(key=lambda x: x[1])
    return out


def _word_class(w: str) -> str | None:
    """The class a correction can replace: an attribute kind, an ordinal, a side, or a noun."""
    lex = load_lexicon()
    for kind, table in (("color", lex.color_words), ("size", lex.size_words), ("material", lex.material_words)):
        if w in table:
            return kind
    if any(k.startswith("rank:") or k == "af:first" or k == "af:last" for k in _TABLE.get(w, ())):
        return "rank"
    if w in ("left", "right", "front", "back"):
        return "side"  # "the second from the right, no, the second from the left": the side is replaced
    if w in STOP_WORDS or w in _TABLE:
        return None
    return "noun"


def _retract(m: re.Match) -> str:
    """Blank the words of a self-corrected phrase that the correction replaces: all of them
    when the new phrase names a noun ("the red mug, sorry, the cup"), else those of a class
    it names again ("the third bottle from my left, I mean the fourth": only "third"); the
    marker itself always."""
    new = {_word_class(w) for w in re.findall(r"[a-z0-9'-]+", m.group("new"))} - {None}
    out = list(m.group(0))
    base = m.start()
    for w in re.finditer(r"[a-z0-9'-]+", m.group("old")):
        if "noun" in new or _word_class(w.group(0)) in new:  # a new noun: a new phrase altogether
            for i in range(m.start("old") + w.start() - base, m.start("old") + w.end() - base):
                out[i] = " "
    for i in range(m.start("marker") - base, m.end("marker") - base):
        out[i] = " "
    return "".join(out)


#: A person handed to ("pass the glue to the girl at the end of the table", "hand the kid the crayons"):
#: the recipient (group ``r``), with what tells them apart, is no destination and no object.
_HANDERS = r"(?:hand|give|pass|bring|fetch|toss|throw|slide|chuck|deliver|get|show|pour)(?:s|ed|ing)?"
_RECIPIENT_RE = re.compile(
    r"\b" + _HANDERS + r"\b[^.,;!?]*?(?P<r>\bto\s+(?:(?:the|my|your|our|his|her|their|this|that|a)\s+)?"
    r"(?:[a-z]+\s+)?(?:" + "|".join(_PERSONS) + r")\b[^.,;!?]*?)(?=\s*(?:[.,;!?]|$|\b(?:and|then)\b))"
    r"|\b" + _HANDERS + r"\s+(?P<r2>(?:the|my|your|our|his|her|their|this|that|a)\s+(?:" + "|".join(_PERSONS)
    + r"))\b(?=\s+(?:the|a|an|some|my|your|this|that|those|these)\b)")

#: Punctuation said aloud in dictation ("... the jar period", "... tray comma and ..."), not after a
#: determiner or preposition ("the comma key", "a period of").
#: The number of a partitive restates the set ("one of the two apples", "either of the three"):
#: no count (the parser keeps none).
_PARTITIVE_N_RE = re.compile(r"\b((?:one|any|either|each|which|whichever|neither|none) of (?:the|these|those) )"
                             r"(two|three|four|five|six|seven|eight|nine|ten|\d+)\b")
#: Texting sign-offs and spellings that need their neighbours (the parser's _chat_signoffs):
#: "4 me" (for me), "k" / "kk" (ok) opening a message or a clause or before thanks, "rn"
#: (right now), kisses ("xx", "xoxo") after the last word.
_CHAT_SIGNOFF_RE = re.compile(r"(?<=[a-z] )4 +(?:me|you|u|us|him|her|them)\b|(?:^|(?<=[,.;!?] ))\s*kk?\b(?=[ ,])"
                              r"|\bkk?(?= +(?:thx|thanks|thank|ty|tyvm|thnx|thanx)\b)|\brn\b"
                              r"|(?<=[a-z0-9] )(?:xx+|xoxo|xo|x)(?=[\s,.!?]*$)")
_SPOKEN_MARK_RE = re.compile(r"(?<!\bthe )(?<!\ba )(?<!\ban )(?<!\bthis )(?<!\bthat )(?<!\bmy )(?<!\byour )"
                             r"(?<!\bof )(?<!\bfor )(?<!\bper )"
                             r"\b(?:comma|period|full\s+stop|fullstop|question\s+mark|exclamation\s+(?:mark|point)|"
                             r"semi\s*colon|new\s+line|new\s+paragraph|next\s+line)\b")


def _blank_recipient(m: re.Match) -> str:
    g = "r" if m.group("r") is not None else "r2"
    a, b = m.start(g) - m.start(), m.end(g) - m.start()
    t = m.group(0)
    return t[:a] + " " * (b - a) + t[b:]


#: Interjections and addresses to an audience ("omg", "lol", "bro", "chat", "let's go", "no
#: way"), content-free at the edges of a message only (:func:`_mask_edges`).
_INTERJECTIONS = frozenset("""
omg omfg lol lmao lmfao rofl haha hahaha hehe lolol xd ngl tbh fr ikr bro bruh brah dude fam guys folks chat
everyone everybody yall gg ggs ez pog poggers hype letsgo wow whoa woah woo woohoo wooo yay yess yesss boom bam
yikes oof dang gosh geez jeez whew phew aha ooh ooo aww great perfect cool awesome excellent lovely brilliant
splendid super good ready understood
team kids class boys girls ladies gentlemen friends sir maam madam boss chief captain coach partner champ kiddo ta
chef shoppers pweese pwease pleeease pleaseee heard behind morning hiya howdy love hun luv oi
crew props cast stagehands lights sound wardrobe
""".split())
_INTERJECTION_PHRASES = ("oh my god", "oh my gosh", "oh my goodness", "oh boy", "oh man", "my god", "my gosh",
                         "let's go", "lets go", "let us go", "here we go", "no way", "no cap", "for real",
                         "y'all", "y all", "nice one", "right then", "alright then", "all right then", "okay then",
                         "ok then", "got it", "and go", "go go go", "go go", "come on", "very good", "good good",
                         "ladies and gentlemen", "boys and girls", "you guys", "my friend", "ma'am",
                         "thanks a bunch", "thanks a lot", "thanks so much", "thank you so much", "much appreciated",
                         "appreciate it", "first things first", "okey dokey", "okie dokie", "uh huh", "uh-huh",
                         "hey there", "hey you", "yes chef", "oui chef", "heard chef", "behind you",
                         "coming through", "attention shoppers", "attention everyone", "quick quick",
                         "i'm begging you", "i am begging you", "i beg you", "pretty please", "bless you",
                         "good morning", "good afternoon", "good evening", "g'day", "hey hey", "my love",
                         "let me check that for you", "let me check", "let me look", "let me see what i can do",
                         "one second", "just a second", "just a moment", "good boy", "good girl", "good dog",
                         "good kitty")
#: Radio procedure words closing a message ("..., over", "..., how copy", "..., out").
_PROCEDURE_PHRASES = ("over and out", "how do you copy", "how copy over", "how copy", "do you copy", "copy that",
                      "copy over", "roger that", "roger over", "please acknowledge", "please confirm",
                      "acknowledge over", "confirm over", "standing by", "stand by", "end of message",
                      "message ends", "over", "out", "copy", "roger", "wilco", "break", "acknowledge", "confirm",
                      "affirmative", "for calling", "for waiting") + (
    # formulas that fill a whole clause (service desk, coach, film set): "Thank you for calling.", "Cut!"
    "thank you for calling", "thanks for calling", "thank you for waiting", "thanks for waiting",
    "is there anything else", "anything else", "will that be all", "i'd be happy to help", "i would be happy to help",
    "happy to help", "i can help with that", "just to confirm", "to confirm", "let me confirm", "one moment please",
    "one moment", "no problem", "of course", "certainly", "sure thing", "absolutely", "you got it", "my pleasure",
    "sounds good", "all set", "no worries", "good question", "everybody listen up", "everyone listen up",
    "listen up", "listen", "attention please", "attention", "heads up", "look here", "look", "quiet on set",
    "quiet please", "quiet", "and action", "action", "cut", "camera rolling", "rolling", "speed", "places everyone",
    "places", "good hustle", "nice hustle", "nice work", "great job", "good job", "well done", "nice job",
    "keep it up", "good work", "great work", "nice try", "good try", "let's do this", "let us do this", "huddle up",
    "bring it in", "time out", "on my whistle", "whistle", "ready set go", "on three", "easy does it", "easy now",
    "steady now", "steady", "careful now", "careful", "be careful", "watch out", "mind out")
#: Radio stations and codes of a call sign opening a message ("Arm one, ...", "Base to arm two, ...").
_STATIONS = ("arm", "robot", "base", "unit", "station", "control", "command", "tower", "bot", "rover", "operator",
             "dispatch", "crew", "cell", "bay", "team", "ground", "mobile", "manipulator", "gripper", "lab", "ops")
_CODES = ("one two three four five six seven eight nine ten niner alpha bravo charlie delta echo foxtrot golf hotel "
          "india juliet kilo lima mike november oscar papa quebec romeo sierra tango uniform victor whiskey xray "
          "yankee zulu actual leader").split()
_CALL = r"(?:{s})(?:\s+(?:{c}|\d+))?".format(s="|".join(_STATIONS), c="|".join(_CODES))
_CALL_SIGN_RE = re.compile(r"^\s*(?:(?:hey|hi|hello|ok|okay|yo)\s+)?" + _CALL + r"(?:\s+to\s+" + _CALL + r")?\s*,"
                           r"(?:\s*this\s+is\s+" + _CALL + r"\s*,)?")
#: A wake word first ("Alexa, ...", "hey Google ...") and a name the message is addressed to ("Props,
#: move the lamp ...", "Coach here: ...", "Right, lads, grab ..."): the addressee.
_WAKE_RE = re.compile(r"^\s*(?:(?:hey|ok|okay|hi|hello|yo)\s+)?(?P<w>alexa|siri|google|cortana|bixby|jarvis|computer|"
                      r"assistant|echo)\b")
_VOCATIVE_RE = re.compile(r"^\s*(?:(?:right|ok|okay|alright|so|now|hey|hi|hello)\s*,?\s*)?(?P<w>[a-z]+"
                          r"(?:\s+(?:one|two|three|four|five|six|seven|eight|nine|ten|\d+))?)"
                          r"(?:\s+here)?\s*[,:!]")
#: Words still open for a noun after them: a word at the end after one of these is no interjection.
_OPEN_WORDS = frozenset("the a an this that these those my your our his her their its of with to from at in on "
                        "into onto by near and or not no very is are was were than for".split())
_EDGE_TRANSPARENT = frozenset("ok okay alright yo hey hi hello so now well um uh oh ah erm hmm yeah yep thanks thank "
                              "please cheers".split())


def _edge_phrase(words: list[str], k: int, table: Iterable[str], singles: frozenset[str] = frozenset()) -> int:
    """How many of ``words[k:]`` spell one phrase of ``table`` (or one word of ``singles``); 0 if none."""
    best = 1 if k < len(words) and words[k] in singles else 0
    for p in table:
        ws = p.split()
        if words[k:k + len(ws)] == ws:
            best = max(best, len(ws))
    return best


def _mask_edges(text: str) -> str:
    """Blank the content-free words at the edges of a message: a radio call sign before the
    first comma when a command follows with no pronoun that could point back at it ("Arm one,
    pick ..."); interjections at the start ("omg grab ...") or at the end after a complete
    phrase ("... the wooden one lol"); and clauses made only of procedure words or
    interjections between punctuation and the end ("..., over", "..., how copy", "..., out").
    Inside a phrase the words stay ("the chat log", "hand it over")."""
    out = list(text)

    def blank(a: int, b: int) -> None:
        for i in range(a, b):
            out[i] = " "
    m = _WAKE_RE.match(text) or _VOCATIVE_RE.match(text)
    if m is not None:
        rest = text[m.end():]
        verb = next((x for x in re.finditer(r"[a-z]+", rest) if _is_verb(x.group(0))), None)
        obj = re.match(r"(?:\s+(?:up|down|out|over|me|us|please|the|a|an|this|that|my|your|[a-z]+est|"
                       r"first|second|third|last|big|small|red|blue|green|black|white|yellow))*\s+([a-z]+)",
                       rest[verb.end():]) if verb is not None else None
        wake = m.re is _WAKE_RE
        word = m.group("w").split()[0]
        lex = load_lexicon()
        if verb is not None and (wake or (word not in lex.category_words and lex.singular(word) not in lex.category_words
                                          and not _is_verb(word) and obj is not None
                                          and obj.group(1) not in ("it", "them", "one", "ones", "this", "that"))):
            for i in range(m.start("w"), m.end("w")):
                out[i] = " "
    m = _CALL_SIGN_RE.match(text)
    if m is not None:
        rest = text[m.end():]
        if not re.search(r"\b(?:it|them|they|him|itself|that one|this one)\b", rest) and any(
                _is_verb(w) for w in re.findall(r"[a-z]+", rest)):
            blank(m.start(), m.end())
    toks = [(t.group(0), t.start(), t.end()) for t in re.finditer(r"[a-z']+|[,.;!?:]", "".join(out))]
    words = [w for w, _, _ in toks]
    n = len(words)

    def run(k: int) -> tuple[int, list[tuple[int, int]], bool]:
        j, found, proc = k, [], False
        while j < n and words[j] not in ",.;!?:":
            mi = _edge_phrase(words, j, _INTERJECTION_PHRASES, _INTERJECTIONS)
            mp = _edge_phrase(words, j, _PROCEDURE_PHRASES)
            if mp > mi:
                found.append((j, j + mp))
                proc, j = True, j + mp
            elif mi:
                found.append((j, j + mi))
                j += mi
            elif words[j] in _EDGE_TRANSPARENT:
                j += 1
            else:
                break
        return j, found, proc
    k = 0
    while k < n:
        if words[k] in ",.;!?:" or not (k == 0 or words[k - 1] in ",.;!?:"
                                        or all(w in _EDGE_TRANSPARENT or w in ",.;!?:" for w in words[:k])):
            k += 1
            continue
        j, found, proc = run(k)
        closed = j >= n or words[j] in ",.;!?:"
        nxt = words[j] if j < n else ""
        if found and (closed or (not proc and (_is_verb(nxt) or nxt in STOP_WORDS))):
            for a, b in found:
                blank(toks[a][1], toks[b - 1][2])
        k = max(j, k + 1)
    end = n
    while end > 0 and words[end - 1] in ",.;!?:":
        end -= 1
    j, found = end, []
    while j > 0:
        hit = max((m for m in range(1, 5) if j - m >= 0
                   and _edge_phrase(words, j - m, _INTERJECTION_PHRASES, _INTERJECTIONS) == m), default=0)
        if hit:
            found.append((j - hit, j))
            j -= hit
        elif words[j - 1] in _EDGE_TRANSPARENT and found:
            j -= 1
        else:
            break
    lex = load_lexicon()
    if found and j > 0 and words[j - 1] not in _OPEN_WORDS and words[j - 1] not in lex.color_words \
            and words[j - 1] not in lex.size_words and words[j - 1] not in lex.material_words:
        for a, b in found:
            blank(toks[a][1], toks[b - 1][2])
    return "".join(out)


_ACTS = r"(?:put|place|move|set|take|bring|drop|stick|lay|hand|give|pop|toss|slide)"
#: An action said again for the same object after a correction marker: the first destination
#: (group ``old`` from its first preposition on) and the marker are retracted.
_REDO_RE = re.compile(r"\b(?P<old>" + _ACTS + r"\b[^,;.!?]*?)(?P<marker>\s*[,;.!]+\s*(?:no\s+wait|sorry|i\s+mean|actually|"
                      r"wait|no|correction)\s*[,;.!]*\s*)(?=" + _ACTS + r"\s+(?:it|that|this)\b)")


def _retract_redo(m: re.Match) -> str:
    old = m.group("old")
    cut = re.search(r"\b(?:to|in|into|on|onto|next|beside|near|under|behind|back|inside|over)\b", old)
    keep = old[:cut.start()] if cut is not None else old
    return keep + " " * (len(old) - len(keep)) + " " * len(m.group("marker"))


def _retract_fronted(m: re.Match) -> str:
    """:func:`_retract_call` when the new clause opens with an action verb."""
    if not _is_verb(_next_word(m.group("new"))):
        return m.group(0)
    return _retract_call(m)


def _retract_call(m: re.Match) -> str:
    """:func:`_retract` for a bare called object only (no determiner, no verb among its words)."""
    if any(w in STOP_WORDS or _is_verb(w) for w in m.group("old").split()):
        return m.group(0)
    return _retract(m)


def _fold(text: str) -> str:
    """Lower case with the same length as the input (offsets stay valid)."""
    if text.isascii():
        return text.lower().replace("`", "'")
    t = unicodedata.normalize("NFC", text)
    if len(t) != len(text):
        t = text
    out = []
    for ch in t:
        lo = ch.lower()
        if ch in "\u2019\u2018`":
            lo = "'"
        out.append(lo if len(lo) == 1 else ch)
    return "".join(out)


#: Chat spellings read as the word they stand for ("ur" = your, "n" = and, "isnt" = not).
_CHAT = {"u": "you", "ur": "your", "ya": "you", "thx": "thanks", "ty": "thanks", "tyvm": "thanks",
         "thnx": "thanks", "thanx": "thanks", "tnx": "thanks", "thnks": "thanks", "n": "and", "w": "with",
         "frm": "from", "btwn": "between", "nxt": "next", "abt": "about", "bc": "because", "cuz": "because",
         "1": "one", "youre": "you", "blew": "blue", "write": "right", "isnt": "not", "dont": "not", "doesnt": "not", "arent": "not", "cant": "not", "wont": "not",
         "didnt": "not", "aint": "not", "r": "are", "im": "i", "pls": "please", "plz": "please",
         "btw": "between", "bw": "between", "blu": "blue", "grn": "green", "blk": "black", "wht": "white",
         "ylw": "yellow", "yllw": "yellow", "frnt": "front", "bck": "back", "nr": "near", "tbl": "table",
         "obj": "object", "ctr": "center", "cntr": "center", "sec": "second", "thrd": "third", "frst": "first",
         "lft": "left", "rght": "right", "rite": "right", "bttm": "bottom", "da": "the", "tha": "the",
         "dat": "that", "dis": "this", "gimme": "give", "lemme": "let"}


def _stop_typo(w: str) -> bool:
    """A swapped-letter spelling of a stop word of 3+ letters ("teh", "adn") that is no
    word of the tables or the lexicon."""
    if len(w) < 3 or w in _TABLE:
        return False
    for i in range(len(w) - 1):
        t = w[:i] + w[i + 1] + w[i] + w[i + 2:]
        if t != w and t in STOP_WORDS:
            lex = load_lexicon()
            return not (w in lex.category_words or w in lex.color_words)
    return False


def _is_verb(w: str) -> bool:
    return any(k.startswith("act:") for b in _verb_base(w) for k in _TABLE.get(b, ()))


def _next_word(after: str) -> str:
    """The letters after optional spaces at the start of ``after`` (may be empty)."""
    m = re.match(r"\s*([a-z]*)", after)  # always matches
    return m[1] if m else ""


def _verb_base(w: str) -> list[str]:
    """Possible base forms of an inflected verb ("picking" -> pick, "dropped" -> drop)."""
    out = [w]
    if w in _IRREGULAR_VERBS:
        out.append(_IRREGULAR_VERBS[w])
    for suf in ("ing", "ed", "es", "s"):
        if w.endswith(suf) and len(w) >= len(suf) + 2:
            stem = w[:-len(suf)]
            out += [stem, stem + "e"]
            if len(stem) > 2 and stem[-1] == stem[-2]:
                out.append(stem[:-1])
    return out


# ----------------------------------------------------------------------------------------
# Keys supplied by a program
# ----------------------------------------------------------------------------------------

def _phrase_words(text: str | None) -> list[str]:
    return re.findall(r"[a-z]+", (text or "").lower())


def _phrase_keys(ph: ObjectPhrase, lex: Lexicon, keys: Counter, *, held: ObjectPhrase | None = None,
                 dest: ObjectPhrase | None = None) -> None:
    if ph.ref == "held":
        keys["ref:held"] += 1
        if held is not None:
            _phrase_keys(held, lex, keys)
        return
    if ph.ref == "destination":
        keys["ref:destination"] += 1
        if dest is not None:
            _phrase_keys(dest, lex, keys)
        return
    for text in (ph.category, ph.part):
        for w in _phrase_words(text):
            for v in _noun_forms(w, lex):
                keys["w:" + v] += 1
        if text:
            for v in _synonym_words(text, lex):
                keys["w:" + v] += 1
    for k, v in ph.attributes:
        keys[f"{k}:{v}"] += 1
        if k == "color":
            keys["color:*"] += 1
        for w in _phrase_words(v):
            if w != v:
                keys[f"{k}:{w}"] += 1
            if k not in ("color", "size", "material"):
                keys["w:" + w] += 1  # state / shape / pattern words are plain words
    for e in ph.exclude:
        keys["neg"] += 1
        _phrase_keys(e, lex, keys)
    if ph.other:
        keys["other"] += 1
        keys["neg"] += 1  # "not that bowl, the other one": one negation word goes with "other"
    if ph.part_of is not None:
        _phrase_keys(ph.part_of, lex, keys)
    if ph.region is not None:
        keys["region:" + ph.region] += len(ph.region.split("_"))  # "back left corner": two side words
        keys["anyregion"] += 1
        keys["w:table"] += 1
        if ph.region != "center":
            keys["anydir"] += 1
    if ph.count is not None:
        keys[f"count:{ph.count}"] += 1
        keys["anycount"] += 1


def _noun_forms(w: str, lex: Lexicon) -> set[str]:
    out = {w, lex.singular(w)}
    return out


def _synonym_words(category: str, lex: Lexicon) -> set[str]:
    """Words of the lexicon synonyms of a category (of the whole phrase and of its head)."""
    out: set[str] = set()
    head = category.split()[-1] if category.split() else category
    for name in {category, head}:
        canon = lex.canonical_category(name)
        if canon is None:
            continue
        out.update(_phrase_words(canon))
        for syn in lex.categories.get(canon, {}).get("synonyms", ()):
            out.update(lex.singular(x) for x in _phrase_words(str(syn)))
    return out


def program_keys(program: Program, lex: Lexicon | None = None) -> Counter:
    """The multiset of meaning keys a program supplies (see the module docstring)."""
    lex = lex or load_lexicon()
    keys: Counter = Counter()
    held: ObjectPhrase | None = None
    dest: ObjectPhrase | None = None
    if len(program.primitives) >= 2:
        keys["multi"] += 1
    for p in program.primitives:
        keys["act:" + p.action] += 1
        _phrase_keys(p.target, lex, keys, held=held, dest=dest)
        for k, a in enumerate(p.anchors):
            keys["rel:" + a.relation] += 1
            keys["anyrel"] += 1
            if a.relation in DIRECTIONAL:
                keys["anydir"] += 1
            if a.negated:
                keys["neg"] += 1
            if a.relation in SUPERLATIVE:
                keys[f"rank:{a.rank}"] += 1
            _phrase_keys(a.phrase, lex, keys, held=held, dest=dest)
        for r, n in p.anchor_free_items:
            keys["af:" + r] += 1
            keys["anyaf"] += 1
            keys[f"rank:{n}"] += 1
            if r in ANCHOR_FREE_DIRECTIONAL or r in ("first", "last"):
                keys["anydir"] += 1
        cues = [p.frame_cue] if p.frame_cue != "unspecified" else []
        cues += list(p.frame_conflict)
        if len(p.frame_conflict) > 1:  # "left of the bowl, my left, from your view": the side is restated
            keys["anyside"] += len(p.frame_conflict) - 1
            keys["anyconflict"] += len(p.frame_conflict) - 1
        for c in cues:
            keys["cue:" + c] += 1
            keys["anycue"] += 1
            keys["anydir"] += 1
        if p.action == "pick" and not p.target.is_held_ref and not p.target.is_destination_ref:
            held = p.target
        if p.action == "place" and p.anchors:
            dest = p.anchors[0].phrase
    return keys


# ----------------------------------------------------------------------------------------
# Word -> candidate keys
# ----------------------------------------------------------------------------------------

def word_keys(word: str, lex: Lexicon | None = None) -> tuple[list[str], str]:
    """Candidate keys of one content word and its class (the class of its first table
    hit; ``word`` when it is only a lexical word)."""
    if lex is None or lex is load_lexicon():
        keys, cls = _word_keys_default(word)
        return list(keys), cls
    return _word_keys(word, lex)


@lru_cache(maxsize=8192)
def _word_keys_default(word: str) -> tuple[tuple[str, ...], str]:
    keys, cls = _word_keys(word, load_lexicon())
    return tuple(keys), cls


def _word_keys(word: str, lex: Lexicon) -> tuple[list[str], str]:
    keys: dict[str, None] = {}
    cls = None
    for f in (word, lex.singular(word)):
        keys["w:" + f] = None
    for base in _verb_base(word):
        for k in _TABLE.get(base, ()):
            if k.startswith("act:"):
                keys[k] = None
                cls = cls or "action"
    for k in _TABLE.get(word, ()) + _TABLE.get(lex.singular(word), ()):
        keys[k] = None
        cls = cls or _class_of(k)
    for kind, table in (("color", lex.color_words), ("size", lex.size_words), ("material", lex.material_words)):
        v = table.get(word)
        if v is not None:
            keys[f"{kind}:{v}"] = None
            cls = cls or kind
            if kind == "size":
                keys.update(dict.fromkeys(
                    ("af:largest", "af:tallest", "rel:larger_than", "rel:taller_than") if v == "large"
                    else ("af:smallest", "af:shortest", "rel:smaller_than", "rel:shorter_than")
                    if v == "small" else ()))
    if word in _SHADES:
        keys["color:*"] = None
        cls = cls or "color"
    canon = lex.canonical_category(word) or lex.canonical_category(lex.singular(word))
    if canon is not None:
        keys.update(dict.fromkeys("w:" + x for x in _phrase_words(canon)))
    return list(keys), cls or "word"


_SHADES = frozenset("light dark bright pale deep pastel vivid neon lighter darker navy".split())


def _class_of(key: str) -> str:
    head = key.split(":", 1)[0]
    return {"rel": "relation", "af": "relation", "rank": "rank", "neg": "negation", "other": "negation",
            "count": "count", "ref": "ref", "cue": "frame", "anycue": "frame", "region": "region",
            "anyregion": "region", "anydir": "relation", "act": "action", "multi": "ref", "anyaf": "relation",
            "w": "word"}.get(head, head)


def _counted(cls: str, word: str = "") -> bool:
    return cls in COUNTED_CLASSES or word in _COUNTED_SIDES


_OPPOSITE = {"left": "af:rightmost", "right": "af:leftmost", "front": "af:backmost", "back": "af:frontmost"}

#: Side and position words, counted like colours ("the middle mug on the middle plate"
#: needs two middle constraints).
_COUNTED_SIDES = frozenset("left right leftmost rightmost middle center centre front frontmost back backmost "
                           "rear".split())


_HOLDING_AFTER = re.compile(r"(?:\W+[a-z']+){0,2}?\W+(?:holding|hold|held|have|has|got|grasped|gripping|"
                            r"gripper|grip|hand|hands|carrying|carry|grabbed|picked|lifted)\b")


def _known_word(w: str, lex: Lexicon) -> bool:
    """A word of this module's tables or of the lexicon is never read as a misspelling
    ("left" is not "lift")."""
    return w in _TABLE or any(b in _TABLE for b in _verb_base(w)) or w in lex.category_words \
        or lex.singular(w) in lex.category_words or w in lex.color_words or w in lex.size_words \
        or w in lex.material_words


def _spelling_vocabulary(supplied_words: Iterable[str], lex: Lexicon) -> list[str]:
    return sorted(set(supplied_words) | _static_vocabulary(lex))


_STATIC_VOCAB: dict[int, frozenset[str]] = {}


def _static_vocabulary(lex: Lexicon) -> frozenset[str]:
    """The table and attribute words (built once per lexicon)."""
    got = _STATIC_VOCAB.get(id(lex))
    if got is None:
        got = frozenset(set(_TABLE) | set(lex.color_words) | set(lex.size_words) | set(lex.material_words))
        _STATIC_VOCAB[id(lex)] = got
    return got


def _near_spelling(w: str, t: str) -> bool:
    """One edit apart; with a 3-letter word only an inserted or dropped letter counts
    ("cupp" ~ "cup", "pik" ~ "pick", but not "cap" ~ "cup")."""
    if w == t or min(len(w), len(t)) < 3:
        return False
    if min(len(w), len(t)) == 3 and len(w) == len(t):
        return False
    return _edit1(w, t)


def _edit1(a: str, b: str) -> bool:
    """Damerau-Levenshtein distance <= 1 (one insertion, deletion, substitution or swap)."""
    if a == b:
        return True
    la, lb = len(a), len(b)
    if abs(la - lb) > 1:
        return False
    if la == lb:
        diff = [i for i in range(la) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    if la > lb:
        a, b = b, a
    i = 0
    while i < len(a) and a[i] == b[i]:
        i += 1
    return a[i:] == b[i + 1:]


# ----------------------------------------------------------------------------------------
# The check
# ----------------------------------------------------------------------------------------

def _all_spans(program: Program) -> list[Span]:
    spans = list(program.unparsed)
    for p in program.primitives:
        spans.extend(p.unparsed)
    return spans


def check_spans(instruction: str, spans: Iterable[Span]) -> list[tuple[str, int, int, str]]:
    """Spans whose offsets fall outside ``instruction`` or whose text differs from the slice."""
    bad = []
    for sp in spans:
        if sp.start < 0 or sp.end > len(instruction) or sp.end < sp.start:
            bad.append((sp.text, sp.start, sp.end, f"offsets outside the instruction (length {len(instruction)})"))
        elif instruction[sp.start:sp.end] != sp.text:
            bad.append((sp.text, sp.start, sp.end,
                        f"text differs from the instruction slice {instruction[sp.start:sp.end]!r}"))
    return bad


def check(instruction: str, program: Program | Mapping[str, Any], *, lexicon: Lexicon | None = None) -> CoverageReport:
    """Check that every content word of ``instruction`` is represented by ``program`` (a
    :class:`Program` or its JSON) or inside one of its ``unparsed`` spans. See the module
    docstring for the rule; returns a :class:`CoverageReport`."""
    if not isinstance(instruction, str):
        raise QueryError("instruction", f"expected a string, got {type(instruction).__name__}")
    lex = lexicon or load_lexicon()
    if isinstance(program, Program):
        prog = program
    elif isinstance(program, Mapping):
        prog = Program.from_json(dict(program))  # QueryError naming the bad field
    else:
        raise QueryError("program", f"expected a Program or its JSON object, got {type(program).__name__}")
    spans = _all_spans(prog)
    bad = check_spans(instruction, spans)
    top = set(prog.unparsed)
    for k, p in enumerate(prog.primitives):
        for sp in p.unparsed:
            if sp not in top:
                bad.append((sp.text, sp.start, sp.end,
                            f"span of primitive {k} is missing from the program's unparsed (their union)"))
    if not prog.primitives:
        return CoverageReport(instruction, (), tuple(bad), tuple(content_words(instruction)), (), error=True)
    supply = program_keys(prog, lex)
    supplied_words = [k[2:] for k in supply if k.startswith("w:")]
    used: Counter = Counter()
    words = content_words(instruction)
    lost, classes = [], []
    prev_color: tuple[str | None, int] = (None, -1)  # the attribute word just before, and its end
    negated_span = False  # a negation scoped over reported words was said before
    for w, s, e in words:
        if any(sp.start <= s and e <= sp.end for sp in spans):
            continue
        if w in _SCOPING_NEGATIONS:
            nxt_w = next((x for x in words if x[1] >= e), None)
            if nxt_w is not None and any(sp.start <= nxt_w[1] and nxt_w[2] <= sp.end for sp in spans):
                negated_span = True
                continue  # "not the rusty one" -> span 'rusty': the negation scopes over the reported words
        if w in ("other", "another", "different") and negated_span:
            continue  # "not the dusty one, the other jar": the contrast with a phrase told by reported words
        keys, cls = word_keys(w, lex)
        color = next((f"{kind}:{table[w]}" for kind, table in (("color", lex.color_words), ("size", lex.size_words),
                                                                ("material", lex.material_words)) if w in table), None)
        if color is not None and color == prev_color[0] and not instruction[prev_color[1]:s].strip(" -"):
            continue  # "navy blue", "stainless steel": one attribute said in two words
        prev_color = (color, e)
        nxt = re.match(r"[\s-]+([a-z]+)", instruction[e:].lower())
        if nxt is not None:  # "royal blue", "stainless steel": a two-word attribute word
            pair = w + " " + nxt.group(1)
            for kind, table in (("color", lex.color_words), ("size", lex.size_words),
                                ("material", lex.material_words)):
                if pair in table and w not in table:
                    keys, cls = [f"{kind}:{table[pair]}"], kind
                    prev_color = (f"{kind}:{table[pair]}", e + nxt.end())
        if w in _COUNTED_SIDES:
            keys = keys + ["anyside"]
            if w in _OPPOSITE and re.search(r"\b(?:last|penultimate|farthest|furthest)\b[\w\s-]{0,24}$",
                                            instruction[:s].lower()):
                keys = keys + [_OPPOSITE[w]]  # "the second-to-last cup from the left" = 2nd from the right
        if w in ("me", "us"):
            before = re.findall(r"[a-z]+", instruction[:s].lower())[-1:]
            giving = bool(before) and any(b in ("hand", "give", "bring", "get", "fetch", "pass", "grab", "find",
                                                "pick", "take", "show", "toss", "throw", "chuck", "slide",
                                                "pour", "deliver", "snag", "nab", "buy", "lend")
                                          for b in _verb_base(before[0]))
            if before == ["to"] and re.search(r"\b(?:hand|handed|give|gave|bring|brought|pass|deliver|fetch|take|get)"
                                              r"\b(?:\W+\w+){0,6}\W+to\s*$", instruction[:s].lower()):
                giving = True  # "bring the cup to me": the recipient
            keys = [k for k in keys if not k.startswith("act:")] if not giving else keys + ["act:pick", "act:place"]
        if w in ("you", "your", "yours") and _HOLDING_AFTER.match(instruction[e:].lower()):
            keys, cls = ["ref:held"], "ref"  # "the one you are holding", "what's in your gripper"
        hits = [k for k in keys if supply.get(k, 0) > 0]
        if hits == ["anyside"]:
            hits = []  # a restated side needs the side itself to be represented
        if not hits and not _known_word(w, lex):  # a misspelling of a supplied word ("cupp", "yelow", "pik")
            forms = {w, lex.singular(w)}  # "lemmons": the plural of a misspelt "lemon"
            for t in _spelling_vocabulary(supplied_words, lex):
                if any(_near_spelling(f, t) for f in forms):
                    tkeys, tcls = word_keys(t, lex)
                    hits += [k for k in tkeys if supply.get(k, 0) > 0]
                    cls = tcls if hits else cls
        restated = w in _COUNTED_SIDES and re.search(
            r"\b(?:my|your|ur|our|robot's|robots|camera's|user's)\s+(?:(?:left|right|front|back)\s+and\s+)?$",
            instruction[max(0, s - 24):s].lower())  # "using your left and right": the cue's own words
        if hits and _counted(cls, w) and not restated:  # "the leftmost cup on my left" states one side
            counted = [k for k in hits if not k.startswith("w:") or cls == "color"]
            free = [k for k in counted if used[k] < supply[k]]
            if free:
                used[free[0]] += 1
            elif counted:
                hits = []
        if not hits:
            lost.append((w, s, e))
            classes.append(cls)
    return CoverageReport(instruction, tuple(lost), tuple(bad), tuple(words), tuple(classes))


def report_lost(program: Program, *, lexicon: Lexicon | None = None) -> Program:
    """The program with every lost content word (:func:`check`) added as an ``unparsed``
    span to every primitive and to the program, so that no primitive executes on a
    dropped word. Programs without primitives, or without lost words, come back as they
    are. (The LLM parser's coverage guard; a parser may use it as a last-resort net, at
    the price of the checker no longer being an independent test of that parser.)"""
    if not program.primitives:
        return program
    rep = check(program.instruction, program, lexicon=lexicon)
    if not rep.lost:
        return program
    from dataclasses import replace

    lost = tuple(Span(program.instruction[s:e], s, e) for _, s, e in rep.lost)

    def merged(spans):
        return tuple(sorted(set(spans) | set(lost), key=lambda x: (x.start, x.end, x.text)))
    return replace(program, primitives=tuple(replace(p, unparsed=merged(p.unparsed)) for p in program.primitives),
                   unparsed=merged(program.unparsed))


def check_corpus(items: Iterable[tuple[str, str, Program | Mapping[str, Any]]], *,
                 lexicon: Lexicon | None = None) -> CorpusCoverage:
    """Run :func:`check` over ``(id, instruction, program)`` triples and summarise.

    This is the helper ``refguard bench parse`` calls: e.g.
    ``check_corpus((r["id"], r["instruction"], parse(r["instruction"])) for r in rows)``."""
    lex = lexicon or load_lexicon()
    n, n_error, failures = 0, 0, []
    by_class: Counter = Counter()
    by_word: Counter = Counter()
    for ident, instruction, program in items:
        n += 1
        rep = check(instruction, program, lexicon=lex)
        n_error += rep.error
        if not rep.ok:
            failures.append((str(ident), rep))
            by_class.update(rep.classes)
            by_word.update(w for w, _, _ in rep.lost)
            if rep.bad_spans:
                by_class["bad-span"] += len(rep.bad_spans)
    return CorpusCoverage(n, len(failures), n_error, dict(sorted(by_class.items())), dict(by_word.most_common()),
                          tuple(failures))


__all__ = ["CoverageReport", "CorpusCoverage", "STOP_WORDS", "FILLER_PHRASES", "check", "check_corpus",
           "check_spans", "content_words", "program_keys", "report_lost", "word_keys"]
