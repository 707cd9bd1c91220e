"""Where one-way mode's rotor-free airwake run is cached (.cache/airwake/KEY).

The rotor-free run is a function of what the CFD reads and nothing else, so
the key is built from exactly that: the cfd, wind, atmosphere and ship
sections (their values in SI with defaults included, so that "16 kt" and
"8.2311 m/s" share a database; the ship section because with one the wind's
direction is ship.heading + ship.wind_over_deck, coupling/case/ship_keys.hpp),
the coupled duration and trim time, and the content of the geometry file
that cfd.geometry.file names (the mesh is cut from it; its name alone would
keep a stale airwake when the ship is edited). The flight simulation's keys
are not in it, so every trajectory flown through one airwake shares it.
"""
import hashlib
import json
from pathlib import Path

SECTIONS = ("cfd", "wind", "atmosphere", "ship")
COUPLING_KEYS = ("coupling.duration", "coupling.trim_time")
GEOMETRY_KEY = "cfd.geometry.file"


def file_sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def cache_key(values, case_dir):
    """16 hex digits from a case's values (key -> value in SI, as
    case_values.Item.values()) and the folder its relative paths start from."""
    key = {k: v for k, v in values.items() if any(k == s or k.startswith(s + ".") for s in SECTIONS)}
    key |= {"duration": values.get(COUPLING_KEYS[0]), "trim_time": values.get(COUPLING_KEYS[1])}
    geometry = values.get(GEOMETRY_KEY)
    if geometry:
        path = Path(geometry) if Path(geometry).is_absolute() else Path(case_dir) / geometry
        key["geometry_sha256"] = file_sha256(path)
    return hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:16]
