#!/usr/bin/env python3
"""Import cycles between the source files of each workspace crate.

A file imports another when it names a path into it (`use crate::a::b`,
`super::x`, `crate::a::f(...)` in code). A parent module's `mod child;`
declarations are not imports; its children naming items of the parent
(`use super::Spec`) are. Prints every cycle and exits 1 if there is one.

    python3 scripts/module-cycles.py [crates/<name> ...]
"""
import pathlib
import re
import sys


def module_of(src, path):
    rel = path.relative_to(src).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("lib", "main", "mod"):
        parts = parts[:-1]
    return tuple(parts)


def files(src):
    return {module_of(src, p): p for p in src.rglob("*.rs")}


def resolve(modules, here, path):
    """The longest module prefix of `path` (a tuple of names) that exists."""
    for n in range(len(path), -1, -1):
        if path[:n] in modules:
            return path[:n]
    return None


def edges(src):
    modules = files(src)
    graph = {m: set() for m in modules}
    for mod, path in modules.items():
        text = re.sub(r"//[^\n]*", "", path.read_text())
        for m in re.finditer(r"\b(crate|super|self)((?:::[A-Za-z_][A-Za-z0-9_]*)+)", text):
            head, tail = m.group(1), [p for p in m.group(2).split("::") if p]
            if head == "crate":
                base = ()
            elif head == "super":
                # The parent of `a/b.rs` and of `a/b/mod.rs` alike.
                base = mod[:-1]
            else:
                base = mod
            # `super::super::x`
            while tail and tail[0] == "super":
                base, tail = base[:-1], tail[1:]
            target = resolve(modules, mod, tuple(base) + tuple(tail))
            if target is None or target == mod:
                continue
            graph[mod].add(target)
    return modules, graph


def cycles(graph):
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    sys.setrecursionlimit(10000)
    for v in graph:
        if v not in index:
            visit(v)
    return out


def main():
    roots = [pathlib.Path(a) for a in sys.argv[1:]] or sorted(
        p.parent for p in pathlib.Path(".").glob("*/*/src") if (p.parent / "Cargo.toml").exists()
    ) + [pathlib.Path("xtask"), pathlib.Path("python")]
    found = 0
    for root in roots:
        src = root / "src"
        if not src.is_dir():
            continue
        modules, graph = edges(src)
        for comp in cycles(graph):
            found += 1
            names = ", ".join(str(modules[m].relative_to(root)) for m in sorted(comp))
            print(f"{root}: {names}")
    if found:
        sys.exit(1)
    print("no import cycles between source files")


if __name__ == "__main__":
    main()
