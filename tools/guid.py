#!/usr/bin/env python3
"""The GUID of modelDescription.xml is derived from the rest of the file.

guid = "{" + uuid-formatted first 32 hex digits of sha256(text with guid="") + "}"

Usage: python3 tools/guid.py check|update modelDescription/modelDescription.xml
  check   exit 1 (and say so) if the guid attribute is not the one derived from the file
  update  rewrite the guid attribute in place
Any change to the XML changes the GUID, so the binary (build.rs compiles the GUID in) and the
XML cannot silently disagree.
"""
import hashlib
import re
import sys

GUID_ATTRIBUTE = re.compile(r'(\sguid=")([^"]*)(")')


def derive(text: str) -> str:
    blanked, count = GUID_ATTRIBUTE.subn(r"\1\3", text, count=1)
    if count != 1:
        sys.exit("no guid attribute found")
    digest = hashlib.sha256(blanked.encode("utf-8")).hexdigest()[:32]
    return "{%s-%s-%s-%s-%s}" % (digest[:8], digest[8:12], digest[12:16], digest[16:20], digest[20:32])


def main() -> int:
    if len(sys.argv) != 3 or sys.argv[1] not in ("check", "update"):
        print(__doc__, file=sys.stderr)
        return 2
    command, path = sys.argv[1], sys.argv[2]
    with open(path, encoding="utf-8", newline="") as f:
        text = f.read()
    match = GUID_ATTRIBUTE.search(text)
    if match is None:
        print(f"{path}: no guid attribute", file=sys.stderr)
        return 1
    expected = derive(text)
    if command == "check":
        if match.group(2) != expected:
            print(f"{path}: guid is {match.group(2)!r}, expected {expected!r} "
                  f"(run: python3 tools/guid.py update {path})", file=sys.stderr)
            return 1
        print(f"{path}: guid {expected} ok")
        return 0
    text = GUID_ATTRIBUTE.sub(lambda m: m.group(1) + expected + m.group(3), text, count=1)
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(text)
    print(f"{path}: guid set to {expected}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
