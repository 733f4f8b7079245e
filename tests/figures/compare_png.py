#!/usr/bin/env python3
"""compare_png.py REFERENCE.png NEW.png [DIFF.png]: exit 0 when the images have the same size
and at most 0.02 % of their pixels differ by more than 24 (of 255) in some channel (a path
moved by a pixel changes ~0.2 %; the same librsvg draws the same pixels); else print
the share that differs, write DIFF.png (changed pixels red on a faded reference) and exit 1."""
import sys
from PIL import Image, ImageChops

ref = Image.open(sys.argv[1]).convert("RGBA")
new = Image.open(sys.argv[2]).convert("RGBA")
if ref.size != new.size:
    print(f"{sys.argv[2]}: size {new.size[0]}x{new.size[1]}, the reference is {ref.size[0]}x{ref.size[1]}")
    sys.exit(1)
diff = ImageChops.difference(ref, new)
changed = [max(p) > 24 for p in diff.getdata()]
share = sum(changed) / len(changed)
if share <= 0.0002:
    sys.exit(0)
print(f"{sys.argv[2]}: {100 * share:.2f} % of the pixels differ from {sys.argv[1]} (tolerance 0.02 %)")
if len(sys.argv) > 3:
    out = Image.blend(ref.convert("RGB"), Image.new("RGB", ref.size, "white"), 0.7)
    red = Image.new("RGB", ref.size, (255, 0, 0))
    mask = Image.new("L", ref.size)
    mask.putdata([255 if c else 0 for c in changed])
    out.paste(red, mask=mask)
    out.save(sys.argv[3])
sys.exit(1)
