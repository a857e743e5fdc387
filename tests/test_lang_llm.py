"""Contract tests of the LLM parser against a local OpenAI-compatible server.

The server is a tiny ``http.server`` on 127.0.0.1 with a random free port that speaks
``POST /v1/chat/completions``; each test queues the reply it should give. Nothing here
touches a hosted model (the module docstring of ``refguard.language.llm`` says so).
"""

from __future__ import annotations

import json
import socket
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from refguard.errors import ConfigError
from refguard.language import parse
from refguard.language.llm import (PROGRAM_SCHEMA, SYSTEM_PROMPT, LLMConfig, LLMError, LLMParser,
                                   program_from_reply, validate_schema)
from refguard.language.query import Program

NO_ATTRS = {"color": None, "size": None, "material": None, "state": None, "shape": None, "pattern": None}


def attrs(**kw) -> dict:
    return {**NO_ATTRS, **kw}


def phrase(category, **kw) -> dict:
    """A phrase with every key the strict schema requires (unset = null / false / [])."""
    d = {"category": category, "attributes": attrs(), "exclude": [], "other": False, "part": None,
         "part_of": None, "region": None, "count": None}
    d.update(kw)
    return d


def anchor(category, relation, relates="target", negated=False, rank=None, **kw) -> dict:
    return {**phrase(category, **kw), "relation": relation, "relates": relates, "negated": negated, "rank": rank}


def simple(category=None, **a) -> dict:
    return {"category": category, "attributes": attrs(**a)}


def prim(action, target, anchors=(), af=(), cue="unspecified", constraints=(), unparsed=(), conflict=()) -> dict:
    return {"action": action, "target": target, "anchors": list(anchors),
            "anchor_free": [{"relation": r, "rank": n} for r, n in af], "frame_cue": cue,
            "frame_conflict": list(conflict), "constraints": list(constraints), "unparsed": list(unparsed)}


HELD = {"ref": "held"}
GOOD = {"primitives": [
    prim("pick", phrase("pepper", attributes=attrs(color="red")), [anchor("cup", "near")],
         constraints=["graspable"]),
    prim("place", HELD, [anchor("plate", "on")], constraints=["support"])],
    "error": None, "unparsed": []}


def completion(content: str) -> dict:
    return {"id": "chatcmpl-test", "object": "chat.completion", "model": "test-model",
            "choices": [{"index": 0, "finish_reason": "stop", "message": {"role": "assistant", "content": content}}]}


class _Handler(BaseHTTPRequestHandler):
    def do_GET(self):  # noqa: N802 (http.server API): only a followed redirect would GET
        srv = self.server
        srv.requests.append({"method": "GET", "path": self.path, "headers": dict(self.headers), "body": None})
        data = json.dumps(completion(json.dumps(GOOD))).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def do_POST(self):  # noqa: N802 (http.server API)
        length = int(self.headers.get("Content-Length", 0))
        body = self.rfile.read(length)
        srv = self.server
        srv.requests.append({"method": "POST", "path": self.path, "headers": dict(self.headers),
                             "body": json.loads(body)})
        status, payload = srv.replies.pop(0) if srv.replies else (500, b'{"error": "no reply queued"}')
        if callable(payload):  # a hostile server: the test writes the whole answer
            try:
                payload(self)
            except (BrokenPipeError, ConnectionResetError):
                pass
            return
        data = payload if isinstance(payload, bytes) else json.dumps(payload).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):  # keep test output quiet
        pass


@pytest.fixture
def server():
    srv = ThreadingHTTPServer(("127.0.0.1", 0), _Handler)
    srv.requests, srv.replies = [], []
    thread = threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)
    thread.start()
    try:
        yield srv
    finally:
        srv.shutdown()
        srv.server_close()
        thread.join(timeout=5)


def _parser(srv, **kw) -> LLMParser:
    host, port = srv.server_address[:2]
    return LLMParser(LLMConfig(base_url=f"http://{host}:{port}/v1", model="test-model", api_key="sk-test",
                               timeout_s=5, **kw))


def test_success_and_request_shape(server):
    server.replies.append((200, completion(json.dumps(GOOD))))
    prog = _parser(server).parse("Pick the red pepper near the cup, and place it onto the plate.")
    assert prog.ok and [p.action for p in prog.primitives] == ["pick", "place"]
    assert prog.primitives[0].target.attr("color") == "red" and prog.primitives[0].target.attr("size") is None
    assert prog.primitives[1].target.is_held_ref and prog.primitives[1].constraints == ("support",)
    # same program as the offline parser
    assert prog.to_json() == parse(prog.instruction).to_json()
    req = server.requests[0]
    assert req["path"] == "/v1/chat/completions"
    assert req["headers"]["Authorization"] == "Bearer sk-test"
    body = req["body"]
    assert body["model"] == "test-model" and body["temperature"] == 0
    assert body["messages"][0]["role"] == "system" and body["messages"][-1]["content"].startswith("Pick the red")
    assert body["response_format"]["type"] == "json_schema"
    assert body["response_format"]["json_schema"]["schema"] == PROGRAM_SCHEMA


def test_constraints_are_recomputed(server):
    bad_constraints = json.loads(json.dumps(GOOD))
    bad_constraints["primitives"][1]["constraints"] = ["graspable"]
    server.replies.append((200, completion(json.dumps(bad_constraints))))
    prog = _parser(server).parse("pick the pepper and put it on the plate")
    assert prog.primitives[1].constraints == ("support",)


def test_invalid_json_content(server):
    server.replies.append((200, completion("Sure! Here is the program: {primitives: [")))
    with pytest.raises(LLMError, match=r"reply.content: not valid JSON"):
        _parser(server).parse("pick the cup")


def test_non_json_http_body(server):
    server.replies.append((200, b"<html>oops</html>"))
    with pytest.raises(LLMError, match="did not return JSON"):
        _parser(server).parse("pick the cup")


@pytest.mark.parametrize("mutate, where", [
    (lambda d: d["primitives"][0].update(action="push"), "reply.content.primitives[0].action"),
    (lambda d: d["primitives"][0]["anchors"][0].update(relation="atop"),
     "reply.content.primitives[0].anchors[0].relation"),
    (lambda d: d["primitives"][0]["target"].update(count="many"), "reply.content.primitives[0].target.count"),
    (lambda d: d["primitives"][0]["target"].update(region="middle"), "reply.content.primitives[0].target.region"),
    (lambda d: d["primitives"][0]["target"].pop("other"), "reply.content.primitives[0].target"),
    (lambda d: d["primitives"][0].update(frame_conflict=["mine"]), "reply.content.primitives[0].frame_conflict[0]"),
    (lambda d: d["primitives"][0].update(unparsed=[{"text": "x", "start": "0", "end": 1}]),
     "reply.content.primitives[0].unparsed[0].start"),
    (lambda d: d.pop("unparsed"), "reply.content.unparsed"),
    (lambda d: d.pop("error"), "reply.content.error"),
    (lambda d: d["primitives"][0].update(extra=1), "reply.content.primitives[0].extra"),
    (lambda d: d["primitives"][0].update(frame_cue="mine"), "reply.content.primitives[0].frame_cue"),
    (lambda d: d.update(primitives="pick"), "reply.content.primitives"),
])
def test_schema_invalid_reply(server, mutate, where):
    d = json.loads(json.dumps(GOOD))
    mutate(d)
    server.replies.append((200, completion(json.dumps(d))))
    with pytest.raises(LLMError) as e:
        _parser(server).parse("pick the cup")
    assert e.value.field.startswith(where)


def test_schema_valid_but_inconsistent_program(server):
    d = json.loads(json.dumps(GOOD))
    d["primitives"][0]["anchors"][0]["relates"] = 3  # no anchor 3
    server.replies.append((200, completion(json.dumps(d))))
    with pytest.raises(LLMError, match="relates"):
        _parser(server).parse("pick the cup")


def test_missing_choices_and_refusal(server):
    server.replies.append((200, {"choices": []}))
    with pytest.raises(LLMError, match="choices"):
        _parser(server).parse("pick the cup")
    server.replies.append((200, {"choices": [{"message": {"role": "assistant", "content": None,
                                                         "refusal": "I can't help with that"}}]}))
    with pytest.raises(LLMError, match="refusal"):
        _parser(server).parse("pick the cup")


def test_http_error_status(server):
    server.replies.append((401, {"error": {"message": "bad key"}}))
    with pytest.raises(LLMError, match="HTTP 401"):
        _parser(server).parse("pick the cup")


def test_unreachable_endpoint():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nothing listens here now
    p = LLMParser(LLMConfig(base_url=f"http://127.0.0.1:{port}/v1", timeout_s=2))
    with pytest.raises(LLMError, match="cannot reach"):
        p.parse("pick the cup")


def test_error_program_passes_through(server):
    server.replies.append((200, completion(json.dumps({"primitives": [], "error": "no action verb found",
                                                       "unparsed": []}))))
    prog = _parser(server).parse("the cup")
    assert prog.primitives == () and prog.error == "no action verb found"


def test_empty_instruction_is_answered_locally(server):
    assert _parser(server).parse("  ").error == "empty instruction"
    assert server.requests == []


def test_config_from_env():
    cfg = LLMConfig.from_env({"REFGUARD_LLM_BASE_URL": "http://127.0.0.1:9/v1", "REFGUARD_LLM_MODEL": "m",
                              "OPENAI_API_KEY": "sk-secret-123"})
    assert (cfg.base_url, cfg.model, cfg.api_key, cfg.url) == ("http://127.0.0.1:9/v1", "m", "sk-secret-123",
                                                              "http://127.0.0.1:9/v1/chat/completions")
    assert "sk-secret-123" not in repr(cfg)
    cfg = LLMConfig.from_env({"OPENAI_BASE_URL": "http://127.0.0.1:9", "REFGUARD_LLM_API_KEY": "a",
                              "OPENAI_API_KEY": "b"})
    assert cfg.api_key == "a" and cfg.model == "gpt-4o"
    assert LLMConfig.from_env({"OPENAI_API_KEY": "k"}).base_url == "https://api.openai.com/v1"
    with pytest.raises(ConfigError, match="REFGUARD_LLM_BASE_URL"):
        LLMConfig.from_env({})
    with pytest.raises(ConfigError, match="base_url"):
        LLMConfig(base_url="ftp://x")
    with pytest.raises(ConfigError, match="REFGUARD_LLM_TIMEOUT"):
        LLMConfig.from_env({"REFGUARD_LLM_BASE_URL": "http://x", "REFGUARD_LLM_TIMEOUT": "soon"})


def test_parse_entry_point_uses_the_environment(server, monkeypatch):
    host, port = server.server_address[:2]
    monkeypatch.setenv("REFGUARD_LLM_BASE_URL", f"http://{host}:{port}/v1")
    monkeypatch.delenv("REFGUARD_LLM_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    server.replies.append((200, completion(json.dumps(GOOD))))
    assert parse("pick the pepper and put it on the plate", parser="llm").ok
    assert "Authorization" not in server.requests[0]["headers"]


def test_unknown_parser_name():
    with pytest.raises(ConfigError, match="parser"):
        parse("pick the cup", parser="gpt")


def test_validator_subset():
    validate_schema({"a": [1, 2]}, {"type": "object", "properties": {"a": {"type": "array",
                                                                          "items": {"type": "integer"}}}})
    with pytest.raises(LLMError, match=r"reply.a\[1\]"):
        validate_schema({"a": [1, "x"]}, {"type": "object", "properties": {"a": {"type": "array",
                                                                              "items": {"type": "integer"}}}})
    with pytest.raises(LLMError):
        validate_schema(True, {"type": "integer"})
    with pytest.raises(LLMError):
        program_from_reply("x", ["not", "an", "object"])


# ---- the new constructs (issue 9): the LLM produces the same program schema ---------------

def _reply_program(server, instruction, prims, unparsed=(), **kw):
    server.replies.append((200, completion(json.dumps({"primitives": prims, "error": None,
                                                       "unparsed": list(unparsed)}))))
    return _parser(server, **kw).parse(instruction)


def _strip(d):
    """The program JSON without the instruction (for comparisons)."""
    return {k: v for k, v in d.items() if k != "instruction"}


CONSTRUCTS = [
    ("take the cup, not the red one",
     [prim("pick", phrase("cup", exclude=[simple(None, color="red")]))],
     {"category": "cup", "attributes": {}, "exclude": [{"category": None, "attributes": {"color": "red"}}]}),
    ("any fruit except the lemon",
     [prim("pick", phrase("fruit", exclude=[simple("lemon")]))],
     {"category": "fruit", "attributes": {}, "exclude": [{"category": "lemon", "attributes": {}}]}),
    ("grab the other cup", [prim("pick", phrase("cup", other=True))],
     {"category": "cup", "attributes": {}, "other": True}),
    ("pick the pudding from the top drawer of the wooden cabinet",
     [prim("pick", phrase("pudding"), [anchor("drawer", "in", part="top drawer",
                                              part_of=simple("cabinet", material="wood"))])],
     None),
    ("put all the red blocks in the bowl",
     [prim("pick", phrase("block", attributes=attrs(color="red"), count="all")),
      prim("place", HELD, [anchor("bowl", "in")])],
     {"category": "block", "attributes": {"color": "red"}, "count": "all"}),
    ("place both moka pots on the stove",
     [prim("pick", phrase("moka pot", count=2)), prim("place", HELD, [anchor("stove", "on")])],
     {"category": "moka pot", "attributes": {}, "count": 2}),
]


@pytest.mark.parametrize("instruction, prims, target", CONSTRUCTS)
def test_new_phrase_constructs(server, instruction, prims, target):
    prog = _reply_program(server, instruction, prims)
    assert prog.ok and not prog.unparsed, prog.to_json()
    if target is not None:
        assert prog.to_json()["primitives"][0]["target"] == target
    # the JSON round-trips through the schema's own reader
    assert Program.from_json(prog.to_json()) == prog


def test_part_region_and_destination_anchors(server):
    prog = _reply_program(server, "pick the pudding from the top drawer of the wooden cabinet",
                          [prim("pick", phrase("pudding"), [anchor("drawer", "in", part="top drawer",
                                                                   part_of=simple("cabinet", material="wood"))])])
    a = prog.to_json()["primitives"][0]["anchors"][0]
    assert a == {"category": "drawer", "attributes": {}, "part": "top drawer",
                 "part_of": {"category": "cabinet", "attributes": {"material": "wood"}},
                 "relation": "in", "relates": "target"}
    prog = _reply_program(server, "pick up the black bowl from the table center and place it on the plate",
                          [prim("pick", phrase("bowl", attributes=attrs(color="black")),
                                [anchor("table", "on", region="center")]),
                           prim("place", HELD, [anchor("plate", "on")])])
    assert prog.primitives[0].anchors[0].phrase.region == "center"
    dest = {"ref": "destination", "relation": "right_of", "relates": "target", "negated": False, "rank": None}
    prog = _reply_program(server, "put the mug on the plate and the pudding to its right",
                          [prim("pick", phrase("mug")), prim("place", HELD, [anchor("plate", "on")]),
                           prim("pick", phrase("pudding")), prim("place", HELD, [dest])])
    assert prog.ok and prog.primitives[3].anchors[0].phrase.is_destination_ref
    assert prog.to_json()["primitives"][3]["anchors"][0] == {"ref": "destination", "relation": "right_of",
                                                            "relates": "target"}
    assert prog.primitives[3].constraints == ("placeable",)


def test_ranks_negation_comparatives(server):
    prog = _reply_program(server, "pick the second cup from the left",
                          [prim("pick", phrase("cup"), af=[("leftmost", 2)])])
    assert prog.primitives[0].anchor_free_items == (("leftmost", 2),)
    prog = _reply_program(server, "pick the third blue block from your right",
                          [prim("pick", phrase("block", attributes=attrs(color="blue")), af=[("rightmost", 3)],
                                cue="robot")])
    assert prog.to_json()["primitives"][0]["anchor_free"] == [{"relation": "rightmost", "rank": 3}]
    prog = _reply_program(server, "pick the second closest cup to the plate",
                          [prim("pick", phrase("cup"), [anchor("plate", "closest_to", rank=2)])])
    assert prog.primitives[0].anchors[0].rank == 2
    prog = _reply_program(server, "pick the cup that is not in the bowl",
                          [prim("pick", phrase("cup"), [anchor("bowl", "in", negated=True)])])
    assert prog.primitives[0].anchors[0].negated and prog.to_json()["primitives"][0]["anchors"][0]["negated"]
    prog = _reply_program(server, "pick the bowl that is bigger than the plate",
                          [prim("pick", phrase("bowl"), [anchor("plate", "larger_than")])])
    assert prog.primitives[0].anchors[0].relation == "larger_than"
    prog = _reply_program(server, "grab the bigger of the two bowls",
                          [prim("pick", phrase("bowl"), af=[("largest", None)])])
    assert prog.ok and not prog.unparsed and prog.primitives[0].anchor_free == ("largest",)
    prog = _reply_program(server, "pick the last bowl", [prim("pick", phrase("bowl"), af=[("last", None)])])
    assert prog.primitives[0].anchor_free == ("last",)


def test_frame_conflict(server):
    instr = "pick the cup from my left, from the robot's view"
    prog = _reply_program(server, instr, [prim("pick", phrase("cup"), af=[("leftmost", None)], cue="user",
                                               conflict=["user", "robot"])])
    p = prog.primitives[0]
    assert p.frame_conflict == ("user", "robot") and p.frame_cue == "unspecified"  # a conflict has no cue
    assert prog.to_json()["primitives"][0]["frame_conflict"] == ["user", "robot"]
    server.replies.append((200, completion(json.dumps({"primitives": [prim("pick", phrase("cup"), conflict=["user"])],
                                                       "error": None, "unparsed": []}))))
    with pytest.raises(LLMError) as e:
        _parser(server).parse(instr)
    assert e.value.field == "reply.content.primitives[0].frame_conflict"


@pytest.mark.parametrize("mutate, field", [
    (lambda p: p["anchors"][0].update(rank=2), "reply.content.primitives[0].anchors[0].rank"),
    (lambda p: p["target"].update(count=1), "reply.content.primitives[0].target.count"),
    (lambda p: p["anchors"][0].update(relation="closest_to", negated=True),
     "reply.content.primitives[0].anchors[0].negated"),
    (lambda p: p["anchor_free"].append({"relation": "middle", "rank": 2}),
     "reply.content.primitives[0].anchor_free[0].rank"),
    (lambda p: p["target"].update(part_of={"category": None, "attributes": attrs()}),
     "reply.content.primitives[0].target.part_of.category"),
])
def test_inconsistent_new_constructs_name_the_field(server, mutate, field):
    p = prim("pick", phrase("cup"), [anchor("plate", "near")])
    mutate(p)
    server.replies.append((200, completion(json.dumps({"primitives": [p], "error": None, "unparsed": []}))))
    with pytest.raises(LLMError) as e:
        _parser(server).parse("pick the cup near the plate")
    assert e.value.field == field, e.value


def test_unparsed_spans_are_validated_and_relocated(server):
    instr = "Put the cup upside down on the rack"
    good = {"text": "upside down", "start": 12, "end": 23}
    prog = _reply_program(server, instr, [prim("pick", phrase("cup")),
                                          prim("place", HELD, [anchor("rack", "on")], unparsed=[good])], [good])
    assert [s.to_json() for s in prog.primitives[1].unparsed] == [good]
    assert [s.to_json() for s in prog.unparsed] == [good]
    # wrong offsets: the text is found again; the program-level list is the union
    prog = _reply_program(server, instr, [prim("pick", phrase("cup")),
                                          prim("place", HELD, [anchor("rack", "on")],
                                               unparsed=[{"text": "upside down", "start": 3, "end": 9}])])
    assert [s.to_json() for s in prog.primitives[1].unparsed] == [good]
    assert [s.to_json() for s in prog.unparsed] == [good]
    # offsets past the end, and a case difference
    prog = _reply_program(server, instr, [prim("pick", phrase("cup")),
                                          prim("place", HELD, [anchor("rack", "on")],
                                               unparsed=[{"text": "UPSIDE down", "start": 90, "end": 101}])])
    assert [s.to_json() for s in prog.unparsed] == [good]
    # text that is not in the instruction
    bad = prim("place", HELD, [anchor("rack", "on")], unparsed=[{"text": "sideways", "start": 12, "end": 20}])
    server.replies.append((200, completion(json.dumps({"primitives": [prim("pick", phrase("cup")), bad],
                                                       "error": None, "unparsed": []}))))
    with pytest.raises(LLMError) as e:
        _parser(server).parse(instr)
    assert e.value.field == "reply.content.primitives[1].unparsed[0]" and "sideways" in e.value.reason
    server.replies.append((200, completion(json.dumps({"primitives": [prim("pick", phrase("cup"))], "error": None,
                                                       "unparsed": [{"text": " ", "start": 3, "end": 4}]}))))
    with pytest.raises(LLMError) as e:
        _parser(server).parse(instr)
    assert e.value.field == "reply.content.unparsed[0].text"


def test_coverage_guard_reports_words_the_model_dropped(server):
    instr = "take the cup, not the red one"
    dropped = [prim("pick", phrase("cup", attributes=attrs(color="red")))]  # the negation is lost
    prog = _reply_program(server, instr, dropped)
    assert [s.to_json() for s in prog.primitives[0].unparsed] == [{"text": "not", "start": 14, "end": 17}]
    assert [s.text for s in prog.unparsed] == ["not"]
    prog = _reply_program(server, instr, dropped, coverage_guard=False)
    assert prog.unparsed == () and prog.primitives[0].unparsed == ()


def test_schema_is_strict_mode_shaped():
    """Every object in the schema lists all its properties as required and forbids others
    (OpenAI strict structured outputs), and the new keys are present."""
    def walk(node):
        if isinstance(node, dict):
            if node.get("type") == "object" and "properties" in node:
                assert set(node["required"]) == set(node["properties"]) and node["additionalProperties"] is False
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
    walk(PROGRAM_SCHEMA)
    prim_props = PROGRAM_SCHEMA["properties"]["primitives"]["items"]["properties"]
    assert {"unparsed", "frame_conflict"} <= set(prim_props)
    phrase_props = prim_props["target"]["anyOf"][1]["properties"]
    assert {"exclude", "other", "part", "part_of", "region", "count"} <= set(phrase_props)
    anchor_alts = prim_props["anchors"]["items"]["anyOf"]
    assert any(a["properties"].get("ref", {}).get("enum") == ["destination"] for a in anchor_alts)
    assert {"negated", "rank"} <= set(anchor_alts[1]["properties"])
    for word in ("unparsed", "exclude", "part_of", "region", "count", "destination", "frame_conflict", "rank",
                 "larger_than", "negated"):
        assert word in SYSTEM_PROMPT


def _all_instructions():
    from importlib import resources
    rows = []
    text = resources.files("refguard").joinpath("data", "parse_eval.jsonl").read_text(encoding="utf-8")
    rows += [json.loads(x)["instruction"] for x in text.splitlines() if x.strip()]
    corpus = resources.files("refguard").joinpath("data", "corpus")
    if corpus.is_dir():
        for f in sorted(corpus.iterdir(), key=lambda x: x.name):
            # heldout9 and heldout10 are the untouched splits (session 6): never parsed in tests; the earlier heldout
            # splits (tuned on since) stay out too
            if f.name.endswith(".jsonl") and f.name not in ("heldout.jsonl", "heldout2.jsonl", "heldout3.jsonl",
                                                            "heldout4.jsonl", "heldout5.jsonl",
                                                            "heldout6.jsonl", "heldout7.jsonl",
                                                            "heldout8.jsonl", "heldout9.jsonl",
                                                            "heldout10.jsonl"):
                rows += [json.loads(x)["instruction"] for x in f.read_text(encoding="utf-8").splitlines()
                         if x.strip()]
    return rows


def test_the_schema_expresses_every_offline_program():
    """Every program the offline parser produces on the project's corpora, answered by a
    model in the strict schema's form, comes back as the same program: the LLM path can
    carry every construct, span and rank the offline parser uses."""
    from refguard.language.llm import strict_json
    n = 0
    for instr in _all_instructions():
        prog = parse(instr)
        if not prog.ok:
            continue
        content = strict_json(prog)
        validate_schema(content, PROGRAM_SCHEMA, "strict")
        back = program_from_reply(instr, completion(json.dumps(content)), coverage_guard=False)
        assert back.to_json() == prog.to_json(), instr
        n += 1
    assert n > 300


def test_worked_examples_are_valid_programs_in_the_strict_form():
    """The few-shot examples follow the schema, their spans match their instructions, they
    lose no word, and each comes back unchanged through the reply path."""
    from refguard.language.coverage import check
    from refguard.language.llm import example_programs, request_body, strict_json
    body = request_body(LLMConfig(base_url="http://127.0.0.1:9/v1"), "pick the cup")
    msgs = body["messages"]
    assert [m["role"] for m in msgs] == ["system"] + ["user", "assistant"] * len(example_programs()) + ["user"]
    for ex in example_programs():
        content = strict_json(ex)
        validate_schema(content, PROGRAM_SCHEMA, "example")
        assert check(ex.instruction, ex).ok, check(ex.instruction, ex).describe()
        back = program_from_reply(ex.instruction, completion(json.dumps(content)))
        assert back == ex


# ---- a hostile endpoint (issue 12, item 3): every case failed on the client before it ----

def _send(handler, data: bytes, *, status=200, length=True, headers=()):
    handler.send_response(status)
    handler.send_header("Content-Type", "application/json")
    for k, v in headers:
        handler.send_header(k, v)
    if length:
        handler.send_header("Content-Length", str(len(data)))
    handler.end_headers()
    handler.wfile.write(data)
    handler.wfile.flush()


def test_the_timeout_is_a_total_deadline_not_a_per_read_one(server):
    """The reply comes in 30 pieces 0.3 s apart: every read is well within the 1 s timeout,
    the whole reply (9 s) is not. The call fails with a timeout and hangs up: the server
    does not get to send the whole reply."""
    import time
    data = json.dumps(completion(json.dumps(GOOD))).encode()
    sent = []

    def trickle(h):
        h.send_response(200)
        h.send_header("Content-Length", str(len(data)))
        h.end_headers()
        step = len(data) // 30 + 1
        for k in range(0, len(data), step):
            h.wfile.write(data[k:k + step])
            h.wfile.flush()
            sent.append(k)
            time.sleep(0.3)
        sent.append("all")

    server.replies.append((200, trickle))
    p = _parser(server)
    p = LLMParser(LLMConfig(base_url=p.config.base_url, model="test-model", timeout_s=1.0))
    with pytest.raises(LLMError, match="did not answer within 1 s") as e:
        p.parse("Pick the red pepper near the cup, and place it onto the plate.")
    assert e.value.field == "endpoint"
    time.sleep(0.7)  # let the server notice the hang-up
    assert "all" not in sent


def test_a_reply_larger_than_the_cap_is_refused(server):
    big = json.dumps(completion(json.dumps(GOOD) + " " * 200_000)).encode()  # valid JSON, 200 kB
    instr = "Pick the red pepper near the cup, and place it onto the plate."
    server.replies.append((200, lambda h: _send(h, big)))  # announced by Content-Length
    with pytest.raises(LLMError, match="announced a reply of") as e:
        _parser(server, max_reply_bytes=50_000).parse(instr)
    assert e.value.field == "reply"
    server.replies.append((200, lambda h: _send(h, big, length=False)))  # no length: read up to the cap
    with pytest.raises(LLMError, match="longer than 50000 bytes"):
        _parser(server, max_reply_bytes=50_000).parse(instr)
    server.replies.append((200, lambda h: _send(h, big, length=False)))  # under the default cap: fine
    assert _parser(server).parse(instr).ok


def test_a_redirect_is_refused_and_the_key_goes_nowhere_else(server):
    def redirect(h):
        _send(h, b"", status=302, headers=[("Location", "/elsewhere/chat/completions")])

    server.replies.append((302, redirect))
    with pytest.raises(LLMError, match="HTTP 302") as e:
        _parser(server).parse("pick the cup")
    assert "redirects are not followed" in e.value.reason
    assert [r["method"] for r in server.requests] == ["POST"]  # no second request, no key forwarded


@pytest.mark.parametrize("content, match", [
    ("[" * 100_000 + "]" * 100_000, "nested more than 64 levels"),
    ('{"primitives": [], "error": ' + "[" * 70 + "]" * 70 + ', "unparsed": []}', "nested more than 64 levels"),
    ('{"primitives": [], "error": null, "unparsed": [{"text": "cup", "start": ' + "9" * 5000 + ', "end": 3}]}',
     "5000 digits"),
    ('{"primitives": [], "error": null, "unparsed": [], "x": NaN}', "is not accepted"),
    ('{"primitives": [], "error": null, "unparsed": [{"text": "cup", "start": 1e999, "end": 3}]}', "out of range"),
])
def test_strict_json_limits_in_the_content(server, content, match):
    server.replies.append((200, completion(content)))
    with pytest.raises(LLMError, match=match) as e:
        _parser(server).parse("pick the cup")
    assert e.value.field == "reply.content"


@pytest.mark.parametrize("body", [b"[" * 100_000 + b"]" * 100_000,
                                  b'{"choices": [], "n": ' + b"7" * 5000 + b"}",
                                  b"\xff\xfe not utf-8"])
def test_strict_json_limits_in_the_body(server, body):
    server.replies.append((200, body))
    with pytest.raises(LLMError, match="did not return JSON") as e:
        _parser(server).parse("pick the cup")
    assert e.value.field == "reply"


@pytest.mark.parametrize("env, name", [
    ({"REFGUARD_LLM_TIMEOUT": "inf"}, "REFGUARD_LLM_TIMEOUT"),
    ({"REFGUARD_LLM_TIMEOUT": "nan"}, "REFGUARD_LLM_TIMEOUT"),
    ({"REFGUARD_LLM_TIMEOUT": "-3"}, "REFGUARD_LLM_TIMEOUT"),
    ({"REFGUARD_LLM_TIMEOUT": "1e9"}, "REFGUARD_LLM_TIMEOUT"),
    ({"REFGUARD_LLM_BASE_URL": "http://[::1"}, "REFGUARD_LLM_BASE_URL"),
    ({"REFGUARD_LLM_BASE_URL": "http://127.0.0.1:99999/v1"}, "REFGUARD_LLM_BASE_URL"),
    ({"REFGUARD_LLM_BASE_URL": "http:///v1"}, "REFGUARD_LLM_BASE_URL"),
    ({"REFGUARD_LLM_BASE_URL": "http://host/v1\r\nX: y"}, "REFGUARD_LLM_BASE_URL"),
    ({"REFGUARD_LLM_BASE_URL": "http://user:pw@host/v1"}, "REFGUARD_LLM_BASE_URL"),
    ({"REFGUARD_LLM_API_KEY": "sk-abc\r\nX-Injected: 1"}, "REFGUARD_LLM_API_KEY"),
    ({"REFGUARD_LLM_API_KEY": "sk abc"}, "REFGUARD_LLM_API_KEY"),
    ({"OPENAI_API_KEY": "sk-\u00e9"}, "OPENAI_API_KEY"),
    ({"REFGUARD_LLM_MODEL": "gpt\n4o"}, "REFGUARD_LLM_MODEL"),
])
def test_every_setting_is_validated_and_named(env, name):
    base = {"REFGUARD_LLM_BASE_URL": "http://127.0.0.1:9/v1"}
    with pytest.raises(ConfigError) as e:
        LLMConfig.from_env({**base, **env})
    assert e.value.field == name
    for v in env.values():
        if "sk" in v:
            assert v not in str(e.value)  # the key is never echoed


@pytest.mark.parametrize("kw, field", [({"timeout_s": float("inf")}, "timeout_s"), ({"timeout_s": True}, "timeout_s"),
                                       ({"max_tokens": 0}, "max_tokens"), ({"max_reply_bytes": 2.5}, "max_reply_bytes"),
                                       ({"temperature": float("nan")}, "temperature"),
                                       ({"coverage_guard": "yes"}, "coverage_guard")])
def test_config_fields_are_validated(kw, field):
    with pytest.raises(ConfigError) as e:
        LLMConfig(base_url="http://127.0.0.1:9/v1", **kw)
    assert e.value.field == field


HALLUCINATED = [
    # an anchor the instruction never mentions
    ("pick the cup", [prim("pick", phrase("cup"), [anchor("plate", "near")])], "plate"),
    # a relation no word says
    ("pick the cup near the bowl", [prim("pick", phrase("cup"), [anchor("bowl", "left_of")])], "left_of"),
    # a view nobody named
    ("pick the leftmost cup", [prim("pick", phrase("cup"), af=[("leftmost", None)], cue="camera")], "camera"),
    # a colour nobody said
    ("pick the cup", [prim("pick", phrase("cup", attributes=attrs(color="red")))], "color"),
    # another object altogether
    ("pick the cup", [prim("pick", phrase("knife"))], "knife"),
    # an anchor-free constraint nobody said
    ("pick the cup", [prim("pick", phrase("cup"), af=[("rightmost", None)])], "rightmost"),
]


@pytest.mark.parametrize("instruction, prims, named", HALLUCINATED)
def test_a_program_naming_what_the_instruction_never_said_falls_back_to_the_offline_parser(
        server, instruction, prims, named):
    prog = _reply_program(server, instruction, prims)
    offline = parse(instruction)
    assert prog.primitives == offline.primitives and prog.unparsed == offline.unparsed
    assert len(prog.notes) == 1 and "parsed offline" in prog.notes[0] and named in prog.notes[0]
    assert prog.to_json()["notes"] == list(prog.notes)  # said in the parse JSON (an additive key)
    assert Program.from_json(prog.to_json()) == prog


def test_the_cross_check_accepts_synonyms_misspellings_and_generic_heads(server):
    from refguard.language.llm import cross_check
    ok = [("pick the aubergine", [prim("pick", phrase("eggplant"))]),
          ("pick the red cupp", [prim("pick", phrase("cup", attributes=attrs(color="red")))]),
          ("grab the wooden bowl", [prim("pick", phrase("bowl", attributes=attrs(material="wood")))]),
          ("grab the green one", [prim("pick", phrase("object", attributes=attrs(color="green")))]),
          ("put the cup in the middle of the table",
           [prim("place", phrase("cup"), [anchor("table", "on", region="center")])]),
          ("pick the cup on my left", [prim("pick", phrase("cup"), af=[("leftmost", None)], cue="user")])]
    for instruction, prims in ok:
        prog = _reply_program(server, instruction, prims)
        assert not prog.notes, (instruction, prog.notes)
        assert cross_check(instruction, prog) == ()


def test_the_cross_check_accepts_every_offline_program():
    """The offline parser names only what it reads: its program for every corpus
    instruction passes the cross-check (so the check does not set aside good programs)."""
    from refguard.language.llm import cross_check
    n = 0
    for instr in _all_instructions():
        prog = parse(instr)
        if prog.primitives:
            assert cross_check(instr, prog) == (), instr
            n += 1
    assert n > 300


def test_cli_parse_llm_says_it_fell_back_and_refuses_bad_settings(server, monkeypatch, capsys):
    """Through `refguard parse --parser llm`: the fallback note is in the JSON; a bad
    setting is one error line naming the variable (exit 2), never a traceback."""
    from refguard.cli import main
    host, port = server.server_address[:2]
    monkeypatch.setenv("REFGUARD_LLM_BASE_URL", f"http://{host}:{port}/v1")
    monkeypatch.delenv("REFGUARD_LLM_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("REFGUARD_LLM_TIMEOUT", raising=False)
    d = {"primitives": [prim("pick", phrase("cup"), [anchor("plate", "near")])], "error": None, "unparsed": []}
    server.replies.append((200, completion(json.dumps(d))))
    assert main(["parse", "--parser", "llm", "--json", "pick the cup"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["primitives"][0]["anchors"] == [] and "plate" in out["notes"][0]
    for name, value in (("REFGUARD_LLM_TIMEOUT", "inf"), ("REFGUARD_LLM_BASE_URL", "http://[::1"),
                        ("REFGUARD_LLM_API_KEY", "sk-1\r\nX: y")):
        monkeypatch.setenv(name, value)
        assert main(["parse", "--parser", "llm", "--json", "pick the cup"]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {name}: ") and "Traceback" not in err and "sk-1" not in err
        monkeypatch.delenv(name)
        monkeypatch.setenv("REFGUARD_LLM_BASE_URL", f"http://{host}:{port}/v1")


def test_ground_with_the_llm_parser_carries_the_fallback_note(server, monkeypatch):
    """`ground` (and `refguard ground --parser llm`) says so too: the result JSON has the
    program's notes (an additive key, present only when there is a note)."""
    from refguard.grounding import ground
    from refguard.scene import parse_scene
    host, port = server.server_address[:2]
    monkeypatch.setenv("REFGUARD_LLM_BASE_URL", f"http://{host}:{port}/v1")
    sc = parse_scene({"schema": "refguard.scene/v1", "cameras": {}, "objects": [
        {"id": "cup_1", "category": "cup", "position": [0.45, 0.0, 0.05], "size": [0.08, 0.08, 0.1]}]})
    d = {"primitives": [prim("pick", phrase("cup"), [anchor("plate", "near")])], "error": None, "unparsed": []}
    server.replies.append((200, completion(json.dumps(d))))
    res = ground(sc, "pick the cup", parser="llm")
    assert res.primitives[0].target == "cup_1" and "plate" in res.to_json()["notes"][0]
    assert "notes" not in ground(sc, "pick the cup").to_json()
