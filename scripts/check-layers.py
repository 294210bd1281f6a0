#!/usr/bin/env python3
"""Checks that every #include in core/, ui/ and app/ follows the layer order of docs/development.md.

core modules, in order (a module includes only base, itself and modules before it):
    base, model, profile, contact, fe, track, mbs, wheelrail, solver, engine, results, study
and mbs includes none of profile, contact, fe, track (the wheel-rail layer couples them to it).
ui/scene includes core (not core/mbs or core/wheelrail: the engine's public headers are its door to them);
ui/widgets includes core the same way and ui/scene; app includes core the same way and ui. core includes
neither ui nor app, ui/scene not ui/widgets.

Usage: check-layers.py SOURCE_DIR     exit 1 and one line per violation when the order is broken
       check-layers.py --self-test    proves the check catches a violation
"""
import pathlib
import re
import sys
import tempfile

CORE_ORDER = ["base", "model", "profile", "contact", "fe", "track", "mbs", "wheelrail", "solver", "engine",
              "results", "study"]
HIDDEN_FROM_UI = {"mbs", "wheelrail"}  # reached through core/engine only
# Modules a module may not include although they come before it: the multibody layer knows nothing of
# profiles, contact, track or FE (the wheel-rail layer couples them).
KEPT_APART = {"mbs": {"profile", "contact", "fe", "track"}}
INCLUDE = re.compile(r'^\s*#\s*include\s*"((?:core|ui|app)/[^"]+)"', re.MULTILINE)


def allowed(source_layer, target):
    """Whether a file of source_layer (e.g. 'core/mbs', 'ui/scene', 'app') may include `target`."""
    parts = target.split("/")
    if source_layer.startswith("core/"):
        module = source_layer.split("/")[1]
        if parts[0] != "core":
            return False
        other = parts[1]
        if other in ("base", module):
            return True
        if module not in CORE_ORDER or other not in CORE_ORDER or other in KEPT_APART.get(module, ()):
            return False
        return CORE_ORDER.index(other) < CORE_ORDER.index(module)
    if parts[0] == "core":
        return parts[1] not in HIDDEN_FROM_UI
    if source_layer == "ui/scene":
        return target.startswith("ui/scene/")
    if source_layer == "ui/widgets":
        return target.startswith("ui/scene/") or target.startswith("ui/widgets/")
    return source_layer == "app"  # app may include ui and app


def layer_of(relative):
    parts = relative.parts
    if parts[0] in ("core", "ui") and len(parts) > 2:
        return f"{parts[0]}/{parts[1]}"
    return parts[0]


def violations(root):
    found = []
    for top in ("core", "ui", "app"):
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".h", ".cpp", ".in") or not path.is_file():
                continue
            relative = path.relative_to(root)
            layer = layer_of(relative)
            text = path.read_text(encoding="utf-8", errors="replace")
            for match in INCLUDE.finditer(text):
                target = match.group(1)
                if not allowed(layer, target):
                    line = text.count("\n", 0, match.start()) + 1
                    found.append(f"{relative}:{line}: {layer} may not include {target} (docs/development.md)")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for name, text in {
            "core/mbs/a.h": '#include "core/base/error.h"\n#include "core/model/schema.h"\n',
            "core/wheelrail/b.h": '#include "core/mbs/a.h"\n#include "core/track/t.h"\n',
            "ui/scene/c.h": '#include "core/engine/model.h"\n',
            "app/d.cpp": '#include "ui/widgets/w.h"\n',
        }.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        assert not violations(root), violations(root)
        bad = {
            "core/mbs/e.h": '#include "core/contact/patch.h"\n',
            "core/track/f.h": '#include "core/wheelrail/b.h"\n',
            "ui/scene/g.h": '#include "core/mbs/a.h"\n',
            "ui/scene/h.h": '#include "ui/widgets/w.h"\n',
            "core/base/i.h": '#include "ui/scene/c.h"\n',
        }
        for name, text in bad.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        caught = {v.split(":")[0] for v in violations(root)}
        assert caught == set(bad), caught
    print("check-layers self-test: every violation caught, no false alarm")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = violations(pathlib.Path(argv[1]))
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) against the layer order")
        return 1
    print("layer order: every include follows it")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
