#!/usr/bin/env python3
"""Import cycles between the source files of each workspace crate.

A file imports another when it names a path into it (`use crate::a::b`
whose name it then uses, brace groups `use super::{a, b}` included,
`super::x`, `crate::a::f(...)` and a child's `kan::Split` in code), followed
through re-exports to the file that defines the item: a `pub use` facade
(a crate root listing its children's items) is no file's import. A parent
module and its children are one module's files, which may refer to each
other (a child's `use super::Spec`, a parent calling into its child);
between sibling modules, each with its children, there is no loop. Prints
every cycle and exits 1 if there is one.

    python3 scripts/module-cycles.py [crates/<name> ...]
    python3 scripts/module-cycles.py --self-test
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


USE = re.compile(r"\b(pub(?:\([a-z]+\))?\s+)?use\s+([^;]+);")


def use_trees(text):
    """Every `use` declaration as (is_pub, parts, name): brace groups
    expanded, `use super::{a::B, c as d};` giving `super::a::B` as `B` and
    `super::c` as `d`."""
    out = []
    for m in USE.finditer(text):
        is_pub = bool(m.group(1))
        tree = re.sub(r"\s+", " ", m.group(2)).strip()
        stack, prefix, token = [], [], ""

        def flush():
            nonlocal token
            token = token.strip()
            if token:
                alias = None
                if " as " in token:
                    token, alias = [t.strip() for t in token.split(" as ", 1)]
                parts = prefix + [p for p in token.split("::") if p]
                if parts and parts[-1] != "*":
                    out.append((is_pub, parts, alias or parts[-1]))
            token = ""

        for ch in tree:
            if ch == "{":
                stack.append(list(prefix))
                prefix = prefix + [p for p in token.strip().split("::") if p]
                token = ""
            elif ch == "}":
                flush()
                prefix = stack.pop() if stack else []
            elif ch == ",":
                flush()
            else:
                token += ch
        flush()
    return out


def without_tests(text):
    """`text` without its inline `#[cfg(test)] mod name { ... }` blocks."""
    while True:
        m = re.search(r"#\[cfg\(test\)\]\s*mod\s+\w+\s*\{", text)
        if not m:
            return text
        depth, i = 1, m.end()
        while i < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        text = text[: m.start()] + text[i:]


def absolute(mod, parts, children):
    """The path from the crate root that `parts`, written in `mod`, names;
    None for another crate's path."""
    head, tail = parts[0], list(parts[1:])
    if head == "crate":
        base = ()
    elif head == "super":
        # The parent of `a/b.rs` and of `a/b/mod.rs` alike.
        base = mod[:-1]
    elif head == "self":
        base = mod
    elif head in children:
        # The 2018 edition's relative paths: a child module of this one.
        base, tail = mod, list(parts)
    else:
        return None
    while tail and tail[0] == "super":
        base, tail = base[:-1], tail[1:]
    return tuple(base) + tuple(tail)


def edges(src):
    """Which file uses which: a path into another file (`crate::a::f`,
    `super::x`, `child::Y`, a `use` of a name the file then uses), followed
    through re-exports to the file that defines the item, so that a crate
    root's `pub use` facade is no file's dependency. A `use` whose name the
    file never uses is a re-export, not a use."""
    # Tests are no part of what a file depends on: a `#[cfg(test)]` module,
    # inline or in a file of its own.
    all_files = files(src)
    texts = {m: re.sub(r"//[^\n]*", "", p.read_text()) for m, p in all_files.items()}
    test_files = {
        mod + (name,)
        for mod, text in texts.items()
        for name in re.findall(r"#\[cfg\(test\)\]\s*(?:pub(?:\([a-z]+\))?\s+)?mod\s+(\w+)\s*;", text)
    }
    modules = {m: p for m, p in all_files.items() if m not in test_files}
    texts = {m: without_tests(texts[m]) for m in modules}
    kids = {
        mod: {m[-1] for m in modules if len(m) == len(mod) + 1 and m[: len(mod)] == mod} for mod in modules
    }
    reexports = {m: {} for m in modules}
    for mod, text in texts.items():
        for is_pub, parts, name in use_trees(text):
            target = absolute(mod, parts, kids[mod])
            if is_pub and target is not None:
                reexports[mod][name] = target

    def resolve(path, depth=0):
        for n in range(len(path), -1, -1):
            if path[:n] in modules:
                module, tail = path[:n], path[n:]
                if tail and tail[0] in reexports[module] and depth < 16:
                    return resolve(reexports[module][tail[0]] + tail[1:], depth + 1)
                return module
        return None

    graph = {m: set() for m in modules}
    for mod, text in texts.items():
        body = USE.sub("", text)
        targets = []
        for m in re.finditer(r"(?<![:\w])([A-Za-z_][A-Za-z0-9_]*)((?:::[A-Za-z_][A-Za-z0-9_]*)+)", body):
            parts = [m.group(1)] + [p for p in m.group(2).split("::") if p]
            targets.append(absolute(mod, parts, kids[mod]))
        for _, parts, name in use_trees(text):
            if re.search(r"\b" + re.escape(name) + r"\b", body):
                targets.append(absolute(mod, parts, kids[mod]))
        for path in targets:
            target = resolve(path) if path is not None else None
            if target is not None and target != mod:
                graph[mod].add(target)
    return modules, graph


def sibling_graph(graph):
    """The edges between sibling modules that the file edges make: an edge
    from `a/x` to `b/y` is one from `a` to `b`, the children of their
    deepest common module. A module and its own children refer to each
    other freely (a child's `super::Spec`, a parent calling into its
    child): they are one module's files. Every module is a node."""
    out = {m: set() for m in graph}
    for a, targets in graph.items():
        for b in targets:
            n = 0
            while n < min(len(a), len(b)) and a[n] == b[n]:
                n += 1
            if n == len(a) or n == len(b):
                continue
            out.setdefault(a[: n + 1], set()).add(b[: n + 1])
            out.setdefault(b[: n + 1], set())
    return out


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


def self_test():
    """The checker on small crates it must judge right: the re-exported
    brace-group loop that slipped past the crate::/super::/self:: reading
    (`learner`'s NetworkShapes), a facade crate root, a parent and its
    children, and a test module, which are no loops."""
    import tempfile

    def judged(tree):
        with tempfile.TemporaryDirectory() as root:
            for name, text in tree.items():
                path = pathlib.Path(root, "src", name)
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(text)
            _, graph = edges(pathlib.Path(root, "src"))
            return sorted(sorted("/".join(m) for m in c) for c in cycles(sibling_graph(graph)))

    looped = {
        "lib.rs": "mod fast;\nmod learners;\n",
        "fast/mod.rs": "use crate::learners::Shapes;\nfn f(s: Shapes) {}\n",
        "learners/mod.rs": "mod fast;\npub(crate) use fast::FastLearner;\npub struct Shapes;\nfn build() { FastLearner::new(); }\n",
        "learners/fast.rs": "use super::{Learner, Shapes};\nuse crate::fast::Engine;\nfn g(e: Engine) {}\n",
    }
    assert judged(looped) == [["fast", "learners"]], judged(looped)
    clean = {
        "lib.rs": "mod a;\nmod b;\npub use a::A;\npub use b::B;\nfn root(x: A) {}\n",
        "a.rs": "use crate::B;\npub struct A;\nfn f(b: B) {}\n#[cfg(test)]\nmod tests {\n    use crate::A;\n}\n",
        "b/mod.rs": "mod c;\nuse c::C;\npub struct B;\nfn g(c: C) {}\n#[cfg(test)]\nmod tests;\n",
        "b/c.rs": "use super::B;\npub struct C;\n",
        "b/tests.rs": "use crate::a::A;\n",
    }
    assert judged(clean) == [], judged(clean)
    # The same crate with `b` using `a` through the facade and `a` using `b`: a loop.
    clean["b/c.rs"] = "use super::B;\nuse crate::A;\npub struct C;\nfn h(a: A) {}\n"
    assert judged(clean) == [["a", "b"]], judged(clean)
    print("module-cycles self-test: ok")


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    roots = [pathlib.Path(a) for a in sys.argv[1:]] or sorted(
        p.parent for p in pathlib.Path(".").glob("*/*/src") if (p.parent / "Cargo.toml").exists()
    ) + [pathlib.Path("xtask"), pathlib.Path("python")]
    found = 0
    for root in roots:
        src = root / "src"
        if not src.is_dir():
            continue
        modules, graph = edges(src)
        for comp in cycles(sibling_graph(graph)):
            found += 1
            names = ", ".join(str(modules[m].relative_to(root)) if m in modules else "::".join(m) for m in sorted(comp))
            print(f"{root}: {names}")
    if found:
        sys.exit(1)
    print("no import cycles between source files")


if __name__ == "__main__":
    main()
