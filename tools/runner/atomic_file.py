"""Results are written atomically: the text goes to a temporary beside the
file, which is renamed over it, so a reader sees the old file or the whole
new one, never a half-written one (the project's rule for every output)."""
import os
from pathlib import Path


def write_atomic(path, text):
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
