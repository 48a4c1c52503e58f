#!/usr/bin/env python3
"""Makes the app's two fonts from the ones egui bundles (epaint_default_fonts 0.37 in the cargo
registry): the same outlines and kerning, only the characters a classroom writes, and no
TrueType hinting (egui's rasterizer, skrifa, auto-hints fonts without instructions).

Usage: python3 fonts/subset.py   (needs fontTools: pip install fonttools; the files it writes are
committed, so neither the build nor the tests run it). Prints each file's size, raw and gzip -9.
"""

import glob
import gzip
import os
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

HERE = os.path.dirname(os.path.abspath(__file__))

# Latin (Spanish and the other Latin-script European languages), Greek, Cyrillic,
# punctuation, super- and subscripts, currency, letterlike symbols, number forms, arrows,
# mathematical operators, technical symbols, box and geometric shapes (whatever of these the
# original has: neither has check marks).
TEXT = (
    "U+0020-007E,U+00A0-024F,U+02B0-036F,U+0370-03FF,U+0400-04FF,U+1E00-1EFF,U+2000-206F,"
    "U+2070-209F,U+20A0-20CF,U+2100-218F,U+2190-23FF,U+2500-27BF,U+FB00-FB06,U+FFFD"
)
# The monospace font sets numbers, code and the scene's labels; anything else in a monospace
# text falls back to the proportional font (the app's font families say so).
NUMBERS = (
    "U+0020-007E,U+00A0-017F,U+0370-03FF,U+2000-206F,U+2070-209F,U+20AC,U+2190-21FF,"
    "U+2200-22FF,U+2500-257F,U+25A0-25FF"
)

FONTS = [
    # (source, output, characters, new family name). The Ubuntu Font Licence asks a modified
    # version to carry the original's name with "derivative X" appended.
    ("Ubuntu-Light.ttf", "Ubuntu-Light-derivative-Omnimod.ttf", TEXT, "Ubuntu Light derivative Omnimod"),
    ("Hack-Regular.ttf", "Hack-derivative-Omnimod.ttf", NUMBERS, "Hack derivative Omnimod"),
]


def source_dir():
    home = os.environ.get("CARGO_HOME", os.path.expanduser("~/.cargo"))
    found = sorted(glob.glob(os.path.join(home, "registry/src/*/epaint_default_fonts-0.37.*/fonts")))
    if not found:
        sys.exit("subset.py: no epaint_default_fonts 0.37 in the cargo registry (run cargo fetch)")
    return found[-1]


def rename(font, family):
    name = font["name"]
    for record in name.names:
        if record.nameID in (1, 16):
            record.string = family
        elif record.nameID == 4:
            record.string = family
        elif record.nameID == 6:
            record.string = family.replace(" ", "-")
        elif record.nameID == 3:
            record.string = family + " (subset)"


def main():
    src = source_dir()
    for source, output, unicodes, family in FONTS:
        options = subset.Options()
        options.layout_features = ["*"]
        options.hinting = False
        options.notdef_outline = True
        options.name_IDs = ["*"]
        options.drop_tables += ["TTFA", "DSIG", "VDMX", "hdmx"]
        font = TTFont(os.path.join(src, source))
        sub = subset.Subsetter(options)
        sub.populate(unicodes=subset.parse_unicodes(unicodes))
        sub.subset(font)
        rename(font, family)
        path = os.path.join(HERE, "files", output)
        font.save(path)
        raw = open(path, "rb").read()
        print(f"{output}: {len(raw)} bytes, {len(gzip.compress(raw, 9))} gzipped")


if __name__ == "__main__":
    main()
