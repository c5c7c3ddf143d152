#!/usr/bin/env python3
"""The docs as a test (ctest label `docs`, docs/docs_tests.md).

Reads README.md, docs/*.md and examples/*/README.md and checks, per file:

- fenced blocks whose info string is `sh test` run with bash -e -o pipefail in a scratch copy of the
  checkout (../shared beside it when the real one has it; build/ is the real build folder, `vomcts` on
  PATH); a fenced `expect` block right after one is the output it must print (stdout then stderr), where
  a line `...` stands for any lines, `...` inside a line for any text, and durations are masked; a block
  that writes a file of the checkout again (a README GIF, a docs/results CSV) must write the same bytes;
- `yaml spec` blocks go through `vomcts sweep --dry-run`, `yaml scenario` blocks through `vomcts check`,
  `yaml expect FILE` blocks replace FILE's `expect:` cases and go through `vomcts test`;
- every `sh` block is either run or says on its first line why not (`# not run by the docs test: ...`);
  `needs=PATH` in the info string skips a block when PATH (relative to the checkout) is absent;
- every table has its header line and as many cells per row as the header;
- every relative link and image resolves (files, and #anchors to headings);
- a table after `<!-- defaults: PLANNER -->` lists parameters (first column, in backticks) whose
  default column must equal `vomcts planners` (and Python's `vomcts.planners()` when importable);
  `<!-- defaults: PLANNER, all -->` also requires every parameter of PLANNER to be listed;
- a table after `<!-- generated: COMMAND -->` is what COMMAND prints (`--regenerate` rewrites it);
- the defaults of a table after `<!-- scenario-defaults -->` equal what an empty scenario resolves to (the
  record's header), for every key the record lists;
- the plugin ABI version docs/sdk.md says 0.2.0 ships is kPluginAbiVersion of core/plugin.hpp.

Usage: run_docs.py --source DIR --build DIR [--vomcts BIN] [FILE.md ...] [--list | --regenerate | --defaults-table PLANNER]
Exit 0 when everything passes; each failure names file:line and what differs.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

NOT_RUN_NOTE = "# not run by the docs test:"
"""First line of an `sh` block the docs test does not run; the reason follows it."""

BLOCK_TIMEOUT_S = 60
"""Default limit per executed block (seconds); a block may set `timeout=N` in its info string."""

TIMEOUT_SCALE = float(os.environ.get("VOMCTS_DOCS_TIMEOUT_SCALE", "1"))
"""Multiplies every limit: the sanitizer build (tests/CMakeLists.txt) runs the same blocks several times slower."""

DURATION = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?:e[-+]?\d+)?\s?(?:ms|us|µs|s)\b")
"""A duration in output (0.83 s, 12 ms, 3us): masked on both sides before matching."""

SKIP_COPY = {".git", "build", "build-asan", "build-fuzz", "runs", "out", "__pycache__"}
"""Top-level folders of the checkout not copied into the scratch copy (build/ is linked instead)."""


class Block:
    def __init__(self, path, line, info, text):
        self.path, self.line, self.text = path, line, text
        words = info.split()
        self.lang = words[0] if words else ""
        self.words = words[1:]
        self.expect = None   # the expect block after it, if any

    def where(self):
        return f"{self.path}:{self.line}"

    def option(self, key, default=None):
        for w in self.words:
            if w.startswith(key + "="):
                return w.split("=", 1)[1]
        return default


FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})(.*)$")


def parse_blocks(path, lines):
    """Fenced blocks of a markdown file, each with the expect block that follows it."""
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        fence, start, body = m.group(2), i + 1, []
        i += 1
        while i < len(lines) and not lines[i].strip().startswith(fence):
            body.append(lines[i][len(m.group(1)):] if lines[i].startswith(m.group(1)) else lines[i])
            i += 1
        i += 1
        block = Block(path, start, m.group(3).strip(), "\n".join(body) + "\n")
        if block.lang == "expect" and blocks and blocks[-1].lang == "sh" and "test" in blocks[-1].words \
                and blocks[-1].expect is None and all(not lines[k].strip() for k in range(blocks[-1].end, start - 1)):
            blocks[-1].expect = block
            continue
        block.end = i
        blocks.append(block)
    return blocks


def prose_lines(lines, keep_code=False):
    """(line number, text) of the lines outside fenced blocks, inline code removed unless keep_code."""
    out, fence = [], None
    for n, line in enumerate(lines, 1):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(2)
            continue
        if fence is not None:
            if line.strip().startswith(fence):
                fence = None
            continue
        out.append((n, line if keep_code else re.sub(r"`[^`]*`", "", line)))
    return out


def slug(heading):
    """GitHub's anchor for a heading."""
    text = re.sub(r"`|\*\*|__", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(lines):
    seen, out = {}, set()
    for _, text in prose_lines(lines, keep_code=True):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", text)
        if not m:
            continue
        s = slug(m.group(1))
        k = seen.get(s, 0)
        seen[s] = k + 1
        out.add(s if k == 0 else f"{s}-{k}")
    return out


LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def check_links(source, rel, lines, has_shared):
    errors, count = [], 0
    for n, text in prose_lines(lines):
        for m in LINK.finditer(text):
            target = m.group(1)
            if re.match(r"^[a-z]+:", target):
                continue
            count += 1
            file_part, _, anchor = target.partition("#")
            here = os.path.dirname(os.path.join(source, rel))
            path = os.path.normpath(os.path.join(here, file_part)) if file_part else os.path.join(source, rel)
            if os.path.relpath(path, os.path.dirname(source)).startswith("shared") and not has_shared:
                continue   # ../shared is optional; without it the link cannot be checked
            if not os.path.exists(path):
                errors.append(f"{rel}:{n}: link '{target}': no such file {os.path.relpath(path, source)}")
                continue
            if anchor and path.endswith(".md"):
                with open(path, encoding="utf-8") as f:
                    if anchor not in anchors(f.read().split("\n")):
                        errors.append(f"{rel}:{n}: link '{target}': {os.path.relpath(path, source)} has no "
                                      f"heading with anchor #{anchor}")
    return errors, count


def check_tables(rel, lines):
    """Every run of table rows starts with a header and a |---| line (a paragraph inside a table breaks it)."""
    errors, prose, header = [], dict(prose_lines(lines)), []
    for n in sorted(prose):
        text = prose[n].strip()
        row = text.startswith("|") and text.endswith("|") and not prose[n].startswith("    ")
        if row and not prose.get(n - 1, "").strip().startswith("|"):
            following = prose.get(n + 1, "").strip()
            if not re.fullmatch(r"\|(\s*:?-+:?\s*\|)+", following):
                errors.append(f"{rel}:{n}: a table row outside a table (no header and |---| line above it)")
            header = cells(lines[n - 1])
        elif row and len(cells(lines[n - 1])) != len(header):
            errors.append(f"{rel}:{n}: {len(cells(lines[n - 1]))} cells, the table's header has {len(header)} "
                          "(a | inside a cell needs a backslash, also in `code`)")
    return errors


def cells(line):
    """The cells of a table row, split at every | without a backslash before it (GitHub's rule)."""
    return re.split(r"(?<!\\)\|", line.strip())[1:-1]


def normalise(text):
    text = DURATION.sub("<duration>", text)
    return "\n".join(l.rstrip() for l in text.strip("\n").split("\n"))


def matches(expected, actual):
    """Whether actual output fits the expected text (`...` lines: any lines; `...` in a line: any text)."""
    parts = []
    for line in normalise(expected).split("\n"):
        if line.strip() == "...":
            parts.append(r"(?:.*\n)*?")
        else:
            parts.append(".*?".join(re.escape(p) for p in line.split("...")) + r"\n")
    return re.fullmatch("".join(parts), normalise(actual) + "\n") is not None


def planner_defaults(vomcts, env):
    """{planner: {param: default}} from `vomcts planners`."""
    out = subprocess.run([vomcts, "planners"], capture_output=True, text=True, env=env, check=True).stdout
    table, current = {}, None
    for line in out.split("\n"):
        m = re.match(r"^(\S+): ", line)
        if m:
            current = table.setdefault(m.group(1), {})
            continue
        m = re.match(r"^  (\w+) \(\w+, default ([^,)]*)", line)
        if m and current is not None:
            current[m.group(1)] = m.group(2)
    return table


def defaults_table(vomcts, env, planner):
    """A planner's parameters as the markdown table a `<!-- defaults: PLANNER, all -->` marker checks."""
    out = subprocess.run([vomcts, "planners"], capture_output=True, text=True, env=env, check=True).stdout
    rows, current = [], None
    for line in out.split("\n"):
        m = re.match(r"^(\S+): ", line)
        if m:
            current = m.group(1)
            continue
        m = re.match(r"^  (\w+) \((\w+), default ([^,)]*)(?:, (range \[[^\]]*\]|one of [^)]*))?\): (.*)$", line)
        if m and current == planner:
            cell = lambda t: t.replace("|", "\\|")
            rows.append(f"| `{m.group(1)}` | {m.group(2)} | {m.group(3)} | {cell(m.group(4) or '')} | "
                        f"{cell(m.group(5))} |")
    if not rows:
        raise SystemExit(f"run_docs.py: vomcts planners lists no parameters of '{planner}'")
    return "\n".join([f"<!-- defaults: {planner}, all -->", "| parameter | type | default | values | meaning |",
                      "|---|---|---|---|---|"] + rows)


def python_defaults(python_path):
    if not python_path:
        return None
    code = ("import json, vomcts; print(json.dumps({p['name']: {q['name']: q['default'] for q in p['params']}"
            " for p in vomcts.planners()}))")
    env = dict(os.environ, PYTHONPATH=python_path)
    r = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        return None
    import json
    return json.loads(r.stdout)


def same_value(a, b):
    a, b = a.strip().strip("`"), b.strip().strip("`")
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def check_defaults(rel, lines, cli, py):
    errors, tables = [], 0
    for n, line in enumerate(lines, 1):
        m = re.match(r"^<!--\s*defaults:\s*([\w-]+)\s*(,\s*all)?\s*-->", line.strip())
        if not m:
            continue
        tables += 1
        planner, complete = m.group(1), bool(m.group(2))
        rows, k = [], n
        while k < len(lines) and not lines[k].startswith("|"):
            k += 1
        while k < len(lines) and lines[k].startswith("|"):
            rows.append((k + 1, [c.strip() for c in lines[k].strip().strip("|").split("|")]))
            k += 1
        if len(rows) < 3 or "default" not in rows[0][1]:
            errors.append(f"{rel}:{n}: defaults marker not followed by a table with a 'default' column")
            continue
        col = rows[0][1].index("default")
        for source, table in (("vomcts planners", cli), ("vomcts.planners()", py)):
            if table is None:
                continue
            if planner not in table:
                errors.append(f"{rel}:{n}: {source} has no planner '{planner}'")
                continue
            listed = set()
            for row_line, cells in rows[2:]:
                name = cells[0].strip("`")
                listed.add(name)
                if name not in table[planner]:
                    errors.append(f"{rel}:{row_line}: {planner} has no parameter '{name}' ({source})")
                elif not same_value(cells[col], str(table[planner][name])):
                    errors.append(f"{rel}:{row_line}: {planner}.{name}: the table says default {cells[col]}, "
                                  f"{source} says {table[planner][name]}")
            missing = sorted(set(table[planner]) - listed) if complete else []
            if missing:
                errors.append(f"{rel}:{n}: the {planner} table lacks {', '.join(missing)} ({source})")
    return errors, tables


GENERATED = re.compile(r"^<!--\s*generated:\s*(.+?)\s*-->$")
"""`<!-- generated: COMMAND -->`: the table after it is COMMAND's output (run from the checkout's root)."""


def generated_tables(source, rel, lines, regenerate):
    """Compares (or, with regenerate, rewrites) every table after a generated: marker; returns errors."""
    errors, out, n = [], [], 0
    while n < len(lines):
        out.append(lines[n])
        m = GENERATED.match(lines[n].strip())
        n += 1
        if not m:
            continue
        start = n
        while n < len(lines) and lines[n].startswith("|"):
            n += 1
        r = subprocess.run(["bash", "-c", m.group(1)], cwd=source, capture_output=True, text=True)
        if r.returncode != 0:
            errors.append(f"{rel}:{start}: '{m.group(1)}' failed ({r.returncode})\n{indent(r.stderr)}")
            out.extend(lines[start:n])
            continue
        made = r.stdout.rstrip("\n").split("\n")
        if made != lines[start:n]:
            errors.append(f"{rel}:{start + 1}: the table differs from what '{m.group(1)}' prints "
                          f"(run_docs.py --regenerate {rel} rewrites it)")
        out.extend(made if regenerate else lines[start:n])
    if regenerate and out != lines:
        with open(os.path.join(source, rel), "w", encoding="utf-8") as f:
            f.write("\n".join(out))
        return []
    return errors


def resolved_defaults(vomcts, env, tmp):
    """The scenario an empty file resolves to, flattened: {"robot.radius": 0.3, ...} (from a record's header)."""
    import json
    empty, record = os.path.join(tmp, "empty.yaml"), os.path.join(tmp, "empty.json")
    with open(empty, "w", encoding="utf-8") as f:
        f.write("{}\n")
    subprocess.run([vomcts, "run", empty, "--planner", "stop", "--max-steps", "1", "--out", record],
                   capture_output=True, env=env, check=True)
    with open(record, encoding="utf-8") as f:
        scenario = json.load(f)["header"]["scenario"]
    flat = {}

    def walk(prefix, node):
        for k, v in node.items():
            if isinstance(v, dict):
                walk(prefix + k + ".", v)
            else:
                flat[prefix + k] = v
    walk("", scenario)
    return flat


def documented_value(text):
    """A default as the key table writes it (10, -0.1, true, code, [1, 1], pi/8, ""), or None if it is prose."""
    import json
    import math
    text = text.strip()
    if text == '""':
        return ""
    m = re.fullmatch(r"pi/(\d+)", text)
    if m:
        return math.pi / int(m.group(1))
    try:
        return json.loads(text)
    except ValueError:
        return text if re.fullmatch(r"[a-z_]+", text) else None


def check_scenario_defaults(rel, lines, resolved):
    """The rows of a table after `<!-- scenario-defaults -->` against what an empty scenario resolves to:
    every key the record's resolved scenario has must carry the documented default. Returns (errors, keys)."""
    errors, checked = [], 0
    for n, line in enumerate(lines, 1):
        if line.strip() != "<!-- scenario-defaults -->":
            continue
        k = n
        while k < len(lines) and not lines[k].startswith("|"):
            k += 1
        header = cells(lines[k])
        col = [c.strip() for c in header].index("default")
        k += 2
        while k < len(lines) and lines[k].startswith("|"):
            row = cells(lines[k])
            keys, first = [], None
            for name in re.findall(r"`([^`]+)`", row[0]):
                if name.startswith(".") and first:
                    name = first.rsplit(".", 1)[0] + name
                first = first or name
                keys.append(name)
            values = [row[col].strip()] if len(keys) == 1 else row[col].strip().split(", ")
            for key, value in zip(keys, values if len(values) == len(keys) else []):
                want = documented_value(value)
                if key in resolved and want is not None:
                    checked += 1
                    got = resolved[key]
                    same = abs(got - want) < 1e-12 if isinstance(got, float) and isinstance(want, (int, float)) \
                        else got == want
                    if not same:
                        errors.append(f"{rel}:{k + 1}: {key}: the table says default {value}, an empty scenario "
                                      f"resolves to {got}")
            k += 1
    return errors, checked


def check_abi(source):
    with open(os.path.join(source, "core/plugin.hpp"), encoding="utf-8") as f:
        m = re.search(r"kPluginAbiVersion\s*=\s*(\d+)", f.read())
    with open(os.path.join(source, "docs/sdk.md"), encoding="utf-8") as f:
        said = re.findall(r"ships\s+(?:plugin ABI\s+)?version\s+(\d+)", f.read())
    if not m:
        return ["core/plugin.hpp: no kPluginAbiVersion"]
    if not said:
        return ["docs/sdk.md: no sentence 'ships version N' naming the plugin ABI version"]
    return [f"docs/sdk.md: says 0.2.0 ships plugin ABI version {v}, core/plugin.hpp has {m.group(1)}"
            for v in said if v != m.group(1)]


def scratch_copy(source, build, root):
    """A copy of the checkout at root/vomcts (build/ linked to the real build), ../shared linked beside it."""
    dest = os.path.join(root, "vomcts")
    os.makedirs(dest)
    for name in os.listdir(source):
        if name in SKIP_COPY:
            continue
        src = os.path.join(source, name)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(dest, name), symlinks=True,
                            ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, os.path.join(dest, name))
    os.symlink(os.path.abspath(build), os.path.join(dest, "build"))
    shared = os.path.join(os.path.dirname(os.path.abspath(source)), "shared")
    if os.path.isdir(shared):
        os.symlink(shared, os.path.join(root, "shared"))
    return dest


def file_stamps(checkout):
    """{relative path: (mtime_ns, size)} of the copy's files (not build/ or ../shared, which are links)."""
    out = {}
    for root, dirs, files in os.walk(checkout):
        dirs[:] = [d for d in dirs if not os.path.islink(os.path.join(root, d))]
        for f in files:
            path = os.path.join(root, f)
            st = os.lstat(path)
            out[os.path.relpath(path, checkout)] = (st.st_mtime_ns, st.st_size)
    return out


def rewritten_differently(source, checkout, before):
    """Files of the checkout a block wrote again whose bytes now differ from the checkout's."""
    errors = []
    for rel, stamp in file_stamps(checkout).items():
        original = os.path.join(source, rel)
        if before.get(rel) == stamp or not os.path.isfile(original):
            continue
        with open(original, "rb") as f, open(os.path.join(checkout, rel), "rb") as g:
            old, new = f.read(), g.read()
        if old != new:
            errors.append(f"it rewrote {rel}, and the new file differs from the committed one "
                          f"({len(new)} vs {len(old)} bytes)")
    return errors


def run_block(block, checkout, env, source):
    before = file_stamps(checkout)
    cwd = os.path.join(checkout, block.option("cwd", "."))
    timeout = float(block.option("timeout", BLOCK_TIMEOUT_S)) * TIMEOUT_SCALE
    try:
        r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", block.text], cwd=cwd, env=env,
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"{block.where()}: did not finish in {timeout:g} s"
    output = r.stdout + r.stderr
    wants_failure = "fails" in block.words
    if (r.returncode != 0) != wants_failure:
        return (f"{block.where()}: exit status {r.returncode}"
                f"{' (the block says it fails)' if wants_failure else ''}\n{indent(output)}")
    if block.expect is not None and not matches(block.expect.text, output):
        return (f"{block.where()}: output differs from the expect block at line {block.expect.line}\n"
                f"  expected:\n{indent(block.expect.text)}\n  got:\n{indent(output)}")
    changed = rewritten_differently(source, checkout, before)
    if changed:
        return f"{block.where()}: " + "; ".join(changed)
    return None


def indent(text):
    return "\n".join("    " + l for l in text.rstrip("\n").split("\n"))


def run_yaml(block, checkout, vomcts, env):
    kind = block.words[0] if block.words else ""
    stem = f"doc_{os.path.basename(block.path).replace('.', '_')}_{block.line}"
    if kind == "spec":
        path = os.path.join(checkout, "experiments", stem + ".yaml")
        cmd = [vomcts, "sweep", path, "--dry-run", "--out", os.path.join(checkout, "runs", stem)]
        text = block.text
    elif kind == "scenario":
        path = os.path.join(checkout, "scenarios", stem + ".yaml")
        cmd, text = [vomcts, "check", path], block.text
    elif kind == "expect" and len(block.words) > 1:
        base = os.path.join(checkout, block.words[1])
        with open(base, encoding="utf-8") as f:
            text = re.sub(r"(?ms)^expect:.*?(?=^\S|\Z)", "", f.read()) + "\n" + block.text
        path = os.path.join(os.path.dirname(base), stem + ".yaml")
        cmd = [vomcts, "test", path]
    else:
        return f"{block.where()}: a yaml block runs as `yaml spec`, `yaml scenario` or `yaml expect FILE`"
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    limit = BLOCK_TIMEOUT_S * TIMEOUT_SCALE
    try:
        r = subprocess.run(cmd, cwd=checkout, env=env, capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return f"{block.where()}: did not finish in {limit:g} s"
    finally:
        os.remove(path)   # later blocks of the page see the checkout as it was
    if r.returncode != 0:
        return f"{block.where()}: vomcts {cmd[1]} failed ({r.returncode})\n{indent(r.stdout + r.stderr)}"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--vomcts", help="default: BUILD/tools/vomcts")
    ap.add_argument("--python-path", help="default: BUILD/python when it holds the package")
    ap.add_argument("--list", action="store_true", help="list the blocks and whether they run; run nothing")
    ap.add_argument("--regenerate", action="store_true",
                    help="rewrite the tables after <!-- generated: ... --> markers in place; run nothing else")
    ap.add_argument("--defaults-table", metavar="PLANNER",
                    help="print PLANNER's parameters as a checked markdown table (to paste into a page); run nothing")
    ap.add_argument("files", nargs="*", help="markdown files relative to the source (default: all)")
    a = ap.parse_args()
    source = os.path.abspath(a.source)
    build = os.path.abspath(a.build)
    vomcts = os.path.abspath(a.vomcts or os.path.join(build, "tools", "vomcts"))
    python_path = a.python_path or os.path.join(build, "python")
    if not os.path.isdir(os.path.join(python_path, "vomcts")):
        python_path = None
    files = a.files or (["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(source, "docs"))
                                                 if f.endswith(".md"))
                        + sorted(f"examples/{d}/README.md" for d in os.listdir(os.path.join(source, "examples"))
                                 if os.path.exists(os.path.join(source, "examples", d, "README.md"))))
    has_shared = os.path.isdir(os.path.join(os.path.dirname(source), "shared"))
    env = dict(os.environ, PATH=os.path.dirname(vomcts) + os.pathsep + os.environ.get("PATH", ""),
               VOMCTS_BINARY=vomcts, LC_ALL="C")
    if python_path:
        env["PYTHONPATH"] = python_path
    if a.defaults_table:
        print(defaults_table(vomcts, env, a.defaults_table))
        return 0
    quiet = a.list or a.regenerate
    cli = None if quiet else planner_defaults(vomcts, env)
    py = None if quiet else python_defaults(python_path)

    errors, ran, not_run, links, tables, scenario_keys = [], [], [], 0, 0, 0
    if not quiet and not a.files:
        errors += check_abi(source)
    with tempfile.TemporaryDirectory(prefix="vomcts_docs_") as tmp:
        for n, rel in enumerate(files):
            with open(os.path.join(source, rel), encoding="utf-8") as f:
                lines = f.read().split("\n")
            if a.regenerate:
                generated_tables(source, rel, lines, True)
                continue
            blocks = parse_blocks(rel, lines)
            if not a.list:
                e, c = check_links(source, rel, lines, has_shared)
                errors += e
                links += c
                errors += check_tables(rel, lines)
                if any(l.strip() == "<!-- scenario-defaults -->" for l in lines):
                    e, c = check_scenario_defaults(rel, lines, resolved_defaults(vomcts, env, tmp))
                    errors += e
                    scenario_keys += c
                errors += generated_tables(source, rel, lines, False)
                e, c = check_defaults(rel, lines, cli, py)
                errors += e
                tables += c
            checkout = None
            for b in blocks:
                runs = (b.lang == "sh" and "test" in b.words) or (b.lang == "yaml" and b.words[:1] in
                                                                  (["spec"], ["scenario"], ["expect"]))
                if not runs:
                    first = b.text.split("\n", 1)[0]
                    if b.lang == "sh" and not first.startswith(NOT_RUN_NOTE):
                        errors.append(f"{b.where()}: an sh block is either `sh test` or starts with "
                                      f"'{NOT_RUN_NOTE} <why>'")
                    not_run.append((b, first[len(NOT_RUN_NOTE):].strip() if first.startswith(NOT_RUN_NOTE)
                                    else f"a {b.lang or 'plain'} block, not a command"))
                    continue
                if a.list:
                    ran.append(b)
                    continue
                if checkout is None:
                    checkout = scratch_copy(source, build, os.path.join(tmp, str(n)))
                needs = b.option("needs")
                if needs and not os.path.exists(os.path.join(checkout, needs)):
                    not_run.append((b, f"skipped: {needs} is absent"))
                    continue
                if b.lang == "sh":
                    error = run_block(b, checkout, env, source)
                else:
                    error = run_yaml(b, checkout, vomcts, env)
                ran.append(b)
                if error:
                    errors.append(error)
    for b in ran:
        print(f"run      {b.where()} {b.lang} {' '.join(b.words)}{' + expect' if b.expect else ''}")
    for b, why in not_run:
        print(f"not run  {b.where()} {b.lang}: {why}")
    print(f"docs: {len(ran)} blocks run, {len(not_run)} not run, {links} links, {tables} defaults tables, "
          f"{scenario_keys} scenario defaults, {len(files)} files")
    for e in errors:
        print("FAIL " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
