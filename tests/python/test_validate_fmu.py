"""scripts/validate_fmu.py gives fmpy's verdict on every name, legal or not."""

import importlib.util
from pathlib import Path

import lark
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load():
    spec = importlib.util.spec_from_file_location("validate_fmu", ROOT / "scripts" / "validate_fmu.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


GRAMMAR = r"""
    name            : identifier | "der(" identifier ("," unsignedinteger)? ")"
    identifier      : bname arrayindices? ("." bname arrayindices?)*
    bname           : nondigit (nondigit|digit)* | qname
    nondigit        : "_" | "a".."z" | "A".."Z"
    digit           : "0".."9"
    qname           : "'" ( qchar | escape )+ "'"
    qchar           : nondigit | digit | "!" | "#" | "$" | "%" | "&" | "(" | ")"
                      | "*" | "+" | "," | "-" | "." | "/" | ":" | ";" | "<" | ">"
                      | "=" | "?" | "@" | "[" | "]" | "^" | "{" | "}" | "|" | "~" | " "
    escape          : "\'" | "\"" | "\?" | "\\" | "\a" | "\b" | "\f" | "\n" | "\r" | "\t" | "\v"
    arrayindices    : "[" unsignedinteger ("," unsignedinteger)* "]"
    unsignedinteger : digit+
    """

NAMES = [
    "particle[1].radius",
    "particle[12345].position.x",
    "particle[7,3].x",
    "cloud.escaped_mass.top",
    "der(particle[2].position.x)",
    "particle[].radius",
    "particle[1a].radius",
    "particle[1]..radius",
    "particle[-1].radius",
    "1particle[1].radius",
    "particle[1].9x",
    "particle [1].radius",
]


def _verdict(parse, parser, name):
    try:
        parse(parser, name)
        return True
    except lark.exceptions.LarkError:
        return False


def test_the_cached_parser_agrees_with_fmpys_on_legal_and_illegal_names():
    module = _load()
    parser = lark.Lark(GRAMMAR, start="name")
    plain = [_verdict(lark.Lark.parse, parser, n) for n in NAMES]
    assert plain.count(True) == 5 and plain.count(False) == 7, plain
    # Twice: the second round answers from the cache.
    for _ in range(2):
        cached = [_verdict(module._cached_parse, parser, n) for n in NAMES]
        assert cached == plain


def test_every_scene_fmu_built_here_validates(built_scene_fmus):
    module = _load()
    assert module.main([str(p) for p in built_scene_fmus]) == 0


@pytest.fixture
def built_scene_fmus():
    fmus = sorted((ROOT / "target" / "fmu").glob("SmallCloud.fmu"))
    if not fmus:
        pytest.fail("target/fmu/SmallCloud.fmu is missing: scripts/test builds every scene's FMU first")
    return fmus
