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
from refguard.language.llm import (PROGRAM_SCHEMA, LLMConfig, LLMError, LLMParser, program_from_reply,
                                   validate_schema)

GOOD = {"primitives": [
    {"action": "pick", "target": {"category": "pepper", "attributes": {"color": "red", "size": None, "material": None}},
     "anchors": [{"category": "cup", "attributes": {"color": None, "size": None, "material": None},
                  "relation": "near", "relates": "target"}],
     "anchor_free": [], "frame_cue": "unspecified", "constraints": ["graspable"]},
    {"action": "place", "target": {"ref": "held"},
     "anchors": [{"category": "plate", "attributes": {"color": None, "size": None, "material": None},
                  "relation": "on", "relates": "target"}],
     "anchor_free": [], "frame_cue": "unspecified", "constraints": ["support"]}],
    "error": None}


def completion(content: str) -> dict:
    return {"id": "chatcmpl-test", "object": "chat.completion", "model": "test-model",
            "choices": [{"index": 0, "finish_reason": "stop", "message": {"role": "assistant", "content": content}}]}


class _Handler(BaseHTTPRequestHandler):
    def do_POST(self):  # noqa: N802 (http.server API)
        length = int(self.headers.get("Content-Length", 0))
        body = self.rfile.read(length)
        srv = self.server
        srv.requests.append({"path": self.path, "headers": dict(self.headers), "body": json.loads(body)})
        status, payload = srv.replies.pop(0) if srv.replies else (500, b'{"error": "no reply queued"}')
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
    assert body["messages"][0]["role"] == "system" and body["messages"][1]["content"].startswith("Pick the red")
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
    (lambda d: d["primitives"][0]["anchors"][0].update(relation="atop"), "reply.content.primitives[0].anchors[0]"),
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
    server.replies.append((200, completion(json.dumps({"primitives": [], "error": "no action verb found"}))))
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
