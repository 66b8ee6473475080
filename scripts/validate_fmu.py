"""`fmpy validate` for FMUs with many structured variable names, with the same verdicts.

fmpy checks every structured name with an Earley parser (lark), about 8 ms per name: 3 minutes for a
cloud of 10^4 parcels, whose 2*10^4 names `particle[i].radius|density` differ only in the index. In
fmpy's grammar an array index is `unsignedinteger : digit+` and nothing else reads its value, so a name
is legal exactly when the name with every index replaced by 1 is: this script parses each such
canonical form once and answers the others from that. Everything else is fmpy's own `validate_fmu`.

Usage: python scripts/validate_fmu.py FMU...   (exit status 1 if any FMU has problems)
"""

import re
import sys

import lark
from fmpy.validation import validate_fmu

_INDEX = re.compile(r"\[[0-9]+(?:,[0-9]+)*\]")
_parse = lark.Lark.parse
_verdicts: dict[tuple[int, str], BaseException | None] = {}


def _canonical(name: str) -> str:
    return _INDEX.sub(lambda m: "[" + ",".join("1" for _ in m.group(0).split(",")) + "]", name)


def _cached_parse(self, text, *args, **kwargs):
    key = (id(self), _canonical(text))
    if key not in _verdicts:
        try:
            _parse(self, key[1], *args, **kwargs)
            _verdicts[key] = None
        except Exception as e:  # noqa: BLE001 - the parser's own error, re-raised below
            _verdicts[key] = e
    error = _verdicts[key]
    if error is not None:
        raise error
    return None


def main(paths: list[str]) -> int:
    lark.Lark.parse = _cached_parse
    try:
        failed = False
        for path in paths:
            problems = validate_fmu(path)
            print(path)
            if problems:
                failed = True
                for p in problems:
                    print("  " + p)
            else:
                print("No problems found.")
        return 1 if failed else 0
    finally:
        lark.Lark.parse = _parse


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
