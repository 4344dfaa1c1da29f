#!/usr/bin/env python3
"""Checks the include rules of ../shared/DESIGN.md ("Who may include whom")
against the code, and prints every break with its file and line.

Inside engine/ a module may include itself, core/, and the modules its arrows
reach (followed transitively), except where DESIGN forbids a path outright:
passes never include scene/ or ecs/ (they take render/'s lists), and nothing
on the runtime path includes reference/. Third-party headers stay in their
rooms. tests/ are exempt: a test may look anywhere. Exits 1 on any break.
"""
import pathlib
import re
import sys

# The arrows of DESIGN.md, one step each.
ARROWS = {
    "core": [],
    "ecs": ["core"],
    "foveation": ["core"],
    "ao": ["core"],
    "image": ["core"],
    "anim": ["core"],
    "gpu": ["core"],
    "graph": ["gpu", "core"],
    "scene": ["ecs", "anim", "ao", "core"],
    "render": ["scene", "gpu", "core"],
    "gaze": ["foveation", "ecs", "core"],
    "passes": ["graph", "foveation", "ao", "render", "core"],
    "reference": ["ao", "foveation", "image", "scene", "core"],
}
FORBIDDEN = {"passes": {"scene", "ecs", "reference"}}

# Third-party headers and the files allowed to include them (path prefixes).
ROOMS = {
    "GLFW/": ["engine/gpu/window"],
    "imgui_impl_glfw": ["game/hud.cpp"],  # Dear ImGui's GLFW backend
    "tiny_gltf": ["engine/scene/gltf"],
    "stb/": ["engine/scene/gltf_image_loader"],  # image headers read before tinygltf decodes
    "OpenImageIO/": ["engine/image/"],
    "EGL/": ["engine/gpu/headless"],
    "embree": ["engine/reference/"],
    "OpenMesh/": ["tools/"],
    "CLI/": ["tools/", "game/main.cpp", "game/walk_options.cpp"],
}


def reachable(module):
    seen, todo = {module, "core"}, list(ARROWS[module])
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo.extend(ARROWS[m])
    return seen - FORBIDDEN.get(module, set())


def main():
    # The tree to check: the argument, else the repository this script is in.
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    root = root.resolve()
    include = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
    breaks = []
    for folder in ("engine", "game", "tools", "examples"):
        for path in sorted((root / folder).rglob("*")) if (root / folder).is_dir() else []:
            if path.suffix not in (".cpp", ".hpp", ".h") or "build" in path.parts:
                continue
            rel = path.relative_to(root).as_posix()
            module = rel.split("/")[1] if folder == "engine" else None
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = include.match(line)
                if not m:
                    continue
                header = m.group(2)
                where = f"{rel}:{number}"
                if m.group(1) == '"' and header.startswith("engine/") and module in ARROWS:
                    target = header.split("/")[1]
                    if target not in reachable(module):
                        breaks.append(f"{where}: {module}/ includes {header}; DESIGN.md allows "
                                      f"{module}/ -> {', '.join(sorted(reachable(module)))}")
                if m.group(1) == '"' and folder == "game" and header.startswith("tools/"):
                    breaks.append(f"{where}: game/ includes {header}; the game uses engine/ only")
                for key, allowed in ROOMS.items():
                    if m.group(1) == "<" and header.startswith(key):
                        if not any(rel.startswith(a) for a in allowed):
                            breaks.append(f"{where}: <{header}> outside its room "
                                          f"({', '.join(allowed)})")
    game_cmake = root / "game" / "CMakeLists.txt"
    if game_cmake.exists() and re.search(r"tools/", game_cmake.read_text()):
        breaks.append("game/CMakeLists.txt: mentions tools/; the game compiles nothing from tools/")
    for line in breaks:
        print(line)
    print(f"include rules: {len(breaks)} break(s)")
    return 1 if breaks else 0


if __name__ == "__main__":
    sys.exit(main())
