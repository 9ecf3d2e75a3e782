#!/usr/bin/env python3
"""Runs every example of README.md and docs/*.md (ctest: doc_examples).

Only the top level of docs/ is reference and is run: docs/notes/ (measurement history, records
of single runs) is not, nor is any other subdirectory.

What counts as an example (fenced blocks only; indented blocks are prose):
  ```yaml   a problem file when it has a top-level `rotor:` key: written to a file and loaded
            with `touchdown info`; a study/identification file otherwise, run only when it
            carries a `# doc-test: COMMAND` line (see below).
  ```sh     every line that starts with `touchdown` is run; a trailing `# exit N` comment says
            the exit status it must end with (default 0).
  ```cpp    extracted by `--extract-cpp DIR` and compiled by tests/package/check.sh against the
            installed package; the C++ blocks of one page are one program, in order.
  ```text   a synopsis when its lines start with `touchdown COMMAND`: `touchdown COMMAND --help`
            must succeed and list every `--option` the synopsis shows; other text blocks are
            prose (output samples, formulas).
A block may carry directives as comment lines (they stay visible to readers):
  # doc-test: COMMAND     run COMMAND instead of the default ({file} = the block's file,
                          {dir} = a fresh output directory); may be repeated
  # doc-test: skip REASON the block is not run (the reason is printed)
  # doc-test: exit N      the block's commands must exit with N
Commands run in a scratch directory that mirrors the repository's top level (problems/ and
tests/ are copies, docs/ and the rest symlinks), so the paths in the docs resolve as they are written; `touchdown` is the
built executable. Exit status: 0 when every example ran as documented, 1 otherwise.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# Seconds a documented command may take; TOUCHDOWN_TEST_TIME_SCALE (4 under `make sanitize`)
# scales it, as it scales the hostile table's budgets.
TIME_SCALE = max(1.0, float(os.environ.get("TOUCHDOWN_TEST_TIME_SCALE", "1") or 1))
COMMAND_TIMEOUT = 300 * TIME_SCALE

# Commands too long for a sanitized build (TIME_SCALE > 1), with the reason: they are skipped
# there and reported as skipped. Their code runs sanitized in the unit tests named.
SANITIZED_SKIP = {
    "touchdown optimize problems/abb_design.yaml":
        "192 simulations: 50 s in a release build, over 20 min under ASan+UBSan (it did not finish in 1200 s); "
        "the study engine and optimizer run sanitized in optimize_tests",
}

FENCE = re.compile(r"^```(\w*)\s*$")


def blocks(path):
    """Yields (language, first line number, text) of every fenced block of a Markdown file."""
    lang, start, lines = None, 0, []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            m = FENCE.match(line.rstrip("\n"))
            if lang is None and m:
                lang, start, lines = m.group(1), n + 1, []
            elif lang is not None and line.startswith("```"):
                yield lang, start, "".join(lines)
                lang = None
            elif lang is not None:
                lines.append(line)
    if lang is not None:
        raise SystemExit(f"{path}:{start - 1}: unterminated code block")


def directives(text):
    out = []
    for line in text.splitlines():
        m = re.match(r"^\s*#\s*doc-test:\s*(.*)$", line)
        if m:
            out.append(m.group(1).strip())
    return out


def sh_commands(text):
    """Joins backslash-continued lines; yields (command, expected exit) for `touchdown` lines."""
    joined, cur = [], ""
    for line in text.splitlines():
        if line.rstrip().endswith("\\"):
            cur += line.rstrip()[:-1] + " "
            continue
        joined.append(cur + line)
        cur = ""
    for line in joined:
        s = line.strip()
        if s.startswith("$ "):
            s = s[2:]
        if not s.startswith("touchdown "):
            continue
        expected = 0
        m = re.search(r"#\s*exit\s+(\d+)\s*$", s)
        if m:
            expected = int(m.group(1))
        s = re.sub(r"\s+#.*$", "", s)
        yield s, expected


class Runner:
    def __init__(self, repo, exe, scratch):
        self.repo, self.exe, self.scratch = repo, exe, scratch
        self.failures, self.ran, self.skipped = [], 0, 0
        for entry in os.listdir(repo):
            if entry.startswith(".") or entry in ("build", "out"):
                continue
            if entry in ("problems", "tests"):
                # copied, so that an example writing into them cannot change the repository
                shutil.copytree(os.path.join(repo, entry), os.path.join(scratch, entry),
                                symlinks=True)
            else:
                os.symlink(os.path.join(repo, entry), os.path.join(scratch, entry))
        os.makedirs(os.path.join(scratch, "examples"))
        # Study and identification examples name their problem relative to their own file, as
        # the files in problems/ do: the examples directory sees the problems too.
        problems = os.path.join(scratch, "problems")
        for entry in os.listdir(problems):
            os.symlink(os.path.join(problems, entry), os.path.join(scratch, "examples", entry))
        self.counter = 0
        self.help_cache = {}

    def run(self, where, command, expected):
        if TIME_SCALE > 1:
            for prefix, reason in SANITIZED_SKIP.items():
                if command.startswith(prefix):
                    self.skipped += 1
                    print(f"{where}: skipped in a sanitized build ({reason})")
                    return
        args = shlex.split(command)
        if args and args[0] == "touchdown":
            args[0] = self.exe
        self.ran += 1
        start = time.monotonic()
        try:
            p = subprocess.run(args, cwd=self.scratch, capture_output=True, text=True,
                               timeout=COMMAND_TIMEOUT)
            print(f"{where}: {command[:70]} -> exit {p.returncode} ({time.monotonic() - start:.1f} s)")
        except subprocess.TimeoutExpired:
            self.failures.append(f"{where}: `{command}` did not finish in {COMMAND_TIMEOUT:g} s")
            return
        if p.returncode != expected:
            tail = (p.stderr or p.stdout).strip().splitlines()[-5:]
            self.failures.append(f"{where}: `{command}` exited {p.returncode}, documented "
                                 f"{expected}\n      " + "\n      ".join(tail))

    def synopsis(self, where, text):
        """Checks a usage synopsis against the program's own --help."""
        for line in text.splitlines():
            words = line.split()
            if len(words) < 2 or words[0] != "touchdown":
                continue
            command = words[1]
            if command not in self.help_cache:
                p = subprocess.run([self.exe, command, "--help"], cwd=self.scratch,
                                   capture_output=True, text=True, timeout=60 * TIME_SCALE)
                self.help_cache[command] = (p.returncode, p.stdout + p.stderr)
            self.ran += 1
            code, help_text = self.help_cache[command]
            if code != 0:
                self.failures.append(f"{where}: `touchdown {command} --help` exited {code}: "
                                     f"the synopsis names a command that does not exist")
                continue
            for option in re.findall(r"(--[a-z][a-z-]*)", line):
                if option not in help_text:
                    self.failures.append(f"{where}: `touchdown {command}` synopsis shows "
                                         f"{option}, which its --help does not list")

    def fresh_dir(self):
        self.counter += 1
        return os.path.join("out", f"example{self.counter}")

    def example(self, md, lang, line, text):
        where = f"{os.path.relpath(md, self.repo)}:{line}"
        ds = directives(text)
        skip = [d for d in ds if d.startswith("skip")]
        if skip:
            self.skipped += 1
            print(f"{where}: skipped ({skip[0][4:].strip() or 'no reason given'})")
            return
        expected = 0
        for d in ds:
            m = re.match(r"exit\s+(\d+)$", d)
            if m:
                expected = int(m.group(1))
        commands = [d for d in ds if not d.startswith("exit") and not d.startswith("skip")]
        if lang == "yaml":
            self.counter += 1
            file = os.path.join("examples", f"example{self.counter}.yaml")
            with open(os.path.join(self.scratch, file), "w", encoding="utf-8") as f:
                f.write(text)
            if not commands:
                if not re.search(r"^rotor:", text, re.M):
                    return  # a study fragment without a command: prose
                commands = ["touchdown info {file}"]
            for c in commands:
                self.run(where, c.format(file=file, dir=self.fresh_dir()), expected)
        elif lang == "text":
            self.synopsis(where, text)
        elif lang in ("sh", "console", "bash"):
            for c in commands:
                self.run(where, c.format(dir=self.fresh_dir()), expected)
            for c, e in sh_commands(text):
                self.run(where, c, e if e else expected)


def markdown_files(repo):
    """README.md and docs/*.md; docs/notes/ and other subdirectories are history, not run."""
    yield os.path.join(repo, "README.md")
    docs = os.path.join(repo, "docs")
    for name in sorted(os.listdir(docs)):
        if name.endswith(".md"):
            yield os.path.join(docs, name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("repo")
    ap.add_argument("--exe", help="the touchdown executable")
    ap.add_argument("--extract-cpp", metavar="DIR",
                    help="write every ```cpp block as DIR/snippetN.cc and exit")
    a = ap.parse_args()
    if a.extract_cpp:
        # The C++ blocks of one Markdown file continue each other (a later block uses the names
        # of an earlier one), so they are one program: the blocks in order, one file per page.
        os.makedirs(a.extract_cpp, exist_ok=True)
        n = 0
        for md in markdown_files(a.repo):
            parts = [f"// {os.path.relpath(md, a.repo)}:{line}\n{text}"
                     for lang, line, text in blocks(md)
                     if lang == "cpp" and "doc-test: skip" not in text]
            if not parts:
                continue
            n += 1
            with open(os.path.join(a.extract_cpp, f"snippet{n}.cc"), "w") as f:
                f.write("".join(parts))
        print(n)
        return 0
    if not a.exe:
        ap.error("--exe is required")
    with tempfile.TemporaryDirectory() as scratch:
        r = Runner(os.path.abspath(a.repo), os.path.abspath(a.exe), scratch)
        for md in markdown_files(a.repo):
            for lang, line, text in blocks(md):
                r.example(md, lang, line, text)
    print(f"{r.ran} commands run, {r.skipped} blocks skipped, {len(r.failures)} failed")
    for f in r.failures:
        print("FAIL " + f)
    return 1 if r.failures else 0


if __name__ == "__main__":
    sys.exit(main())
