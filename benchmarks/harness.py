"""What every benchmark shares: repeated timing with medians and spreads, goals, markdown tables, the machine."""

from __future__ import annotations

import os
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path


@dataclass
class Stat:
    """Seconds over repeated runs: the median, and the interquartile range as the spread."""

    samples: list[float]

    @property
    def median(self) -> float:
        return statistics.median(self.samples)

    @property
    def q1(self) -> float:
        return _quantile(self.samples, 0.25)

    @property
    def q3(self) -> float:
        return _quantile(self.samples, 0.75)

    def ms(self, digits: int = 3) -> str:
        """'median (q1–q3) ms', the spread format used in every table."""
        return f"{self.median * 1e3:.{digits}f} ({self.q1 * 1e3:.{digits}f}–{self.q3 * 1e3:.{digits}f})"

    def s(self, digits: int = 2) -> str:
        return f"{self.median:.{digits}f} ({self.q1:.{digits}f}–{self.q3:.{digits}f})"


def _quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    if len(ordered) == 1:
        return ordered[0]
    pos = q * (len(ordered) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(ordered) - 1)
    return ordered[lo] + (ordered[hi] - ordered[lo]) * (pos - lo)


def repeat(fn: Callable[[], object], runs: int, warmup: int = 1) -> Stat:
    """Wall time of ``fn`` over ``runs`` calls after ``warmup`` untimed ones (JIT, caches, lazy GL state)."""
    for _ in range(warmup):
        fn()
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return Stat(out)


@dataclass
class Goal:
    name: str
    target: str
    measured: str
    met: bool | None  # None: not measured in this run (say why in ``measured``)

    @property
    def verdict(self) -> str:
        return {True: "**met**", False: "**not met**", None: "not measured"}[self.met]


@dataclass
class Table:
    headers: list[str]
    rows: list[list[str]]
    caption: str = ""

    def markdown(self) -> str:
        lines = [f"*{self.caption}*", ""] if self.caption else []
        lines.append("| " + " | ".join(self.headers) + " |")
        lines.append("|" + "|".join("---" for _ in self.headers) + "|")
        lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in self.rows]
        return "\n".join(lines)


@dataclass
class Section:
    """One figure: what was measured, its tables, its goals, and notes (profiles, caveats, fixes)."""

    title: str
    intro: str
    tables: list[Table] = field(default_factory=list)
    goals: list[Goal] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def markdown(self) -> str:
        parts = [f"## {self.title}", "", self.intro, ""]
        for table in self.tables:
            parts += [table.markdown(), ""]
        if self.goals:
            parts += [goal_table(self.goals).markdown(), ""]
        for note in self.notes:
            parts += [note, ""]
        return "\n".join(parts)


def goal_table(goals: list[Goal]) -> Table:
    return Table(["goal", "target", "measured", "verdict"], [[g.name, g.target, g.measured, g.verdict] for g in goals])


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def memory_gib() -> float:
    try:
        with open("/proc/meminfo", encoding="utf-8") as handle:
            for line in handle:
                if line.startswith("MemTotal"):
                    return int(line.split()[1]) / 2**20
    except OSError:
        pass
    return float("nan")


def versions(names: list[str]) -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def machine_table(gl_renderer: str, gl_version: str, extra: dict[str, str]) -> Table:
    rows = [
        ["CPU", cpu_name()],
        ["cores (os.cpu_count)", str(os.cpu_count())],
        ["memory", f"{memory_gib():.1f} GiB"],
        ["OS", f"{platform.system()} {platform.release()}"],
        ["GL renderer", gl_renderer],
        ["GL version", gl_version],
    ]
    rows += [[k, v] for k, v in extra.items()]
    return Table(["machine", ""], rows)


def ratio(a: float, b: float) -> str:
    """'b / a' as a readable factor ('12.3×'), guarding a zero denominator."""
    return f"{b / a:.1f}×" if a > 0 else "∞"


def rig_head(obj: Path, out: Path) -> Path:
    """``mimika rig OBJ --out OUT`` in a fresh process, as a user runs it, from this checkout; returns OUT."""
    root = Path(__file__).resolve().parents[1]
    subprocess.run([sys.executable, "-m", "game", "rig", str(obj), "--out", str(out), "--quiet"], check=True,
                   env={**os.environ, "PYTHONPATH": str(root)}, capture_output=True, text=True)
    return out
