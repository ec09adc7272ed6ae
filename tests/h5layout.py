"""Checks a gr-tools HDF5 file with h5py, a reader independent of lib/io/h5file:
every text is a str (variable-length UTF-8), every count an integer, every
dataset has a "units" text and every floating-point attribute NAME a
NAME_units text beside it, and each unit is the one the man pages (the
section 5 pages given) show in brackets for that name. Prints one line per
fault and exits 1 if there is any.

usage: h5layout.py FILE PAGE.5 [PAGE.5 ...]
"""
import re
import sys

import h5py
import numpy

COUNTS = {"format_version", "frequencies", "complete", "independent", "transient_cycles", "measured_cycles",
          "samples_per_cycle", "steps_per_sample", "decoupled"}


def page_units(paths):
    """name -> set of units the pages show: '.TP', '.B a, b', then '[unit]' in the item's text."""
    units = {}
    for path in paths:
        lines = open(path).read().split("\n")
        for i, line in enumerate(lines):
            if line != ".TP" or i + 1 >= len(lines) or not lines[i + 1].startswith(".B "):
                continue
            text = []
            for more in lines[i + 2:]:
                if more.startswith(".TP") or more.startswith(".SH") or more.startswith(".PP"):
                    break
                text.append(more)
            found = re.match(r"[^\[]*\[([^\]]*)\]", " ".join(text))
            for name in lines[i + 1][3:].split(","):
                units.setdefault(name.strip(), set()).add(found.group(1) if found else None)
    return units


def main():
    path, pages = sys.argv[1], sys.argv[2:]
    documented = page_units(pages)
    faults = []
    seen = {"datasets": 0, "attributes": 0}

    def unit_agrees(where, name, unit):
        if unit not in documented.get(name, set()):
            faults.append(f"{where}: unit '{unit}' is not what the man pages show for {name}: {documented.get(name)}")

    def check_attributes(obj):
        for name, value in obj.attrs.items():
            where = f"{obj.name} attribute {name}"
            kind = obj.attrs.get_id(name).dtype
            seen["attributes"] += 1
            if kind.kind in ("S", "O", "U"):
                if not isinstance(value, str):
                    faults.append(f"{where}: {type(value).__name__}, not str")
                elif h5py.check_string_dtype(kind) is None or h5py.check_string_dtype(kind).encoding != "utf-8" \
                        or h5py.check_string_dtype(kind).length is not None:
                    faults.append(f"{where}: not a variable-length UTF-8 string")
            elif name in COUNTS:
                if not numpy.issubdtype(kind, numpy.integer):
                    faults.append(f"{where}: a count stored as {kind}")
            elif numpy.issubdtype(kind, numpy.floating):
                unit = obj.attrs.get(name + "_units")
                if not isinstance(unit, str) or not unit:
                    faults.append(f"{where}: no {name}_units text")
                else:
                    unit_agrees(where, name, unit)
            else:
                faults.append(f"{where}: neither text, count nor physical ({kind})")

    def visit(name, obj):
        check_attributes(obj)
        if isinstance(obj, h5py.Dataset):
            seen["datasets"] += 1
            unit = obj.attrs.get("units")
            if not isinstance(unit, str) or not unit:
                faults.append(f"{obj.name}: no units text")
            else:
                unit_agrees(obj.name, name.split("/")[-1], unit)

    with h5py.File(path, "r") as f:
        check_attributes(f)
        f.visititems(visit)
    for fault in faults:
        print(f"{path}: {fault}")
    # What it looked at, for a test to compare with h5dump's list.
    print(f"datasets={seen['datasets']} attributes={seen['attributes']}")
    sys.exit(1 if faults else 0)


main()
