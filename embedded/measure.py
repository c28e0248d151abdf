"""Sizes of the cross-compiled controllers: flash, RAM, stack of a step, instructions per step.

- Flash: the input sections (``.text*``, ``.rodata*``) the linker kept in a PIL image
  (``--gc-sections``: init, step and what they call), from its map file, split into the
  controller and its law (the generated C) and the C library members they pull in
  (newlib's libm and its errno glue, libgcc).
- RAM: ``sizeof`` the controller's state struct, as the harness reports it (no static
  storage in the generated C; the stack is counted apart).
- Stack: a static bound over the call graph of ``<prefix>_step`` in the linked image, from
  its disassembly (each function's pushes and ``sub sp`` summed, calls and tail calls
  followed; the generated functions' frames agree with gcc's ``-fstack-usage``), and the
  deepest a step went in the emulator (stack painting), which the bound must cover.
- Instructions per step: counted in the emulator (:mod:`embedded.pil`), over the trace's
  valid samples and apart over its refused ones.
"""

from __future__ import annotations

import re
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Frame", "call_graph", "flash", "stack_bound", "stack_usage"]

_INPUT_SECTION = re.compile(
    r"^ (\.(?:text|rodata)\S*)\s*\n?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", re.M
)
_FUNCTION = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
_INSN = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")
_REGS = re.compile(r"\{([^}]*)\}")
_IMM = re.compile(r"#(\d+)")
_TARGET = re.compile(r"^[0-9a-f]+ <([^>+]+)>$")


def flash(map_file: Path, generated: tuple[str, ...]) -> dict[str, int]:
    """Bytes of ``.text*`` + ``.rodata*`` kept in the image, by origin: ``code`` (objects
    named in ``generated``, e.g. the controller's and its law's), ``libm`` (libm.a,
    libgcc.a and libc's errno), ``other`` (the harness and its runtime)."""
    text = map_file.read_text()
    text = text.split("Linker script and memory map", 1)[1]
    out = {"code": 0, "libm": 0, "other": 0}
    for _, _, size, origin in _INPUT_SECTION.findall(text):
        obj = Path(origin.split("(")[0]).name if "(" not in origin else origin
        if any(obj == f"{g}.o" for g in generated):
            out["code"] += int(size, 16)
        elif "libm.a(" in origin or "libgcc.a(" in origin or "lib_a-errno.o" in origin:
            out["libm"] += int(size, 16)
        else:
            out["other"] += int(size, 16)
    return out


@dataclass(frozen=True)
class Frame:
    """One function of the image: the bytes it pushes or reserves, whom it calls, and how
    many floating-point divisions and square roots it holds."""

    name: str
    frame: int
    calls: frozenset[str]
    divsqrt: int


def _count_regs(operands: str) -> tuple[int, int]:
    """(registers, bytes each) of a ``{...}`` register list: d registers 8 bytes."""
    m = _REGS.search(operands)
    if not m:
        return 0, 4
    count, width = 0, 4
    for part in m.group(1).split(","):
        part = part.strip()
        if part.startswith("d"):
            width = 8
        if "-" in part:
            lo, hi = part.split("-")
            count += int(hi.lstrip("rsd")) - int(lo.lstrip("rsd")) + 1
        elif part:
            count += 1
    return count, width


def call_graph(elf: Path, objdump: str = "arm-none-eabi-objdump") -> dict[str, Frame]:
    """Every function of ``elf`` with its frame and callees, from ``objdump -d``."""
    proc = subprocess.run([objdump, "-d", "--no-show-raw-insn", str(elf)], capture_output=True,
                          text=True, check=True)  # fmt: skip
    functions: dict[str, Frame] = {}
    name: str | None = None
    frame = divsqrt = 0
    calls: set[str] = set()

    def close() -> None:
        if name is not None:
            functions[name] = Frame(name, frame, frozenset(calls - {name}), divsqrt)

    for line in proc.stdout.splitlines():
        fm = _FUNCTION.match(line)
        if fm:
            close()
            name, frame, divsqrt, calls = fm.group(2), 0, 0, set()
            continue
        im = _INSN.match(line)
        if not im or name is None:
            continue
        op, args = im.group(2), im.group(3).split("@")[0].strip()
        if op in ("push", "push.w", "vpush") or (op.startswith("stmdb") and args.startswith("sp!")):
            n, width = _count_regs(args)
            frame += n * width
        elif re.match(r"subw?(\.w)?$", op) and re.match(r"sp,\s*(sp,\s*)?#", args):
            frame += int(_IMM.search(args).group(1))  # type: ignore[union-attr]
        elif re.match(r"subs?(\.w)?$", op) and re.match(r"sp,\s*(sp,\s*)?[rl]", args):
            raise ValueError(f"{elf}: {name} moves sp by a register: no static bound")
        elif re.search(r"\[sp, #-(\d+)\]!", args):
            frame += int(re.search(r"\[sp, #-(\d+)\]!", args).group(1))  # type: ignore[union-attr]
        elif re.match(r"b(l|lx)?(eq|ne|cs|cc|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)?(\.w|\.n)?$", op):
            tm = _TARGET.match(args)
            if tm:
                calls.add(tm.group(1))
        if op.startswith(("vdiv", "vsqrt")):
            divsqrt += 1
    close()
    return functions


def stack_bound(graph: Mapping[str, Frame], root: str) -> tuple[int, list[str]]:
    """The deepest sum of frames along a call path from ``root`` (a tail call counted as
    nested: an upper bound), and that path. Raises on recursion."""
    memo: dict[str, tuple[int, list[str]]] = {}

    def walk(fn: str, on_path: frozenset[str]) -> tuple[int, list[str]]:
        if fn in on_path:
            raise ValueError(f"recursion through {fn}: no static stack bound")
        if fn in memo:
            return memo[fn]
        f = graph[fn]
        best: tuple[int, list[str]] = (0, [])
        for c in sorted(f.calls):
            if c in graph:
                best = max(best, walk(c, on_path | {fn}), key=lambda b: b[0])
        memo[fn] = (f.frame + best[0], [fn, *best[1]])
        return memo[fn]

    return walk(root, frozenset())


def divsqrt_on(graph: Mapping[str, Frame], root: str) -> int:
    """Floating-point divisions and square roots in the functions ``root`` reaches."""
    seen: set[str] = set()
    todo = [root]
    while todo:
        fn = todo.pop()
        if fn in seen or fn not in graph:
            continue
        seen.add(fn)
        todo.extend(graph[fn].calls)
    return sum(graph[f].divsqrt for f in seen)


def stack_usage(su_files: list[Path]) -> dict[str, int]:
    """gcc's ``-fstack-usage`` (``file:line:col:function bytes kind``) per function; raises
    on a frame that is not ``static`` (dynamic or bounded)."""
    out: dict[str, int] = {}
    for path in su_files:
        for line in path.read_text().splitlines():
            where, size, kind = line.rsplit("\t", 2)
            if kind != "static":
                raise ValueError(f"{path}: {where} has a {kind} frame")
            out[where.rsplit(":", 1)[1]] = int(size)
    return out


_BRANCH = re.compile(
    r"^(b|cbz|cbnz)(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)?(\.w|\.n)?$"
)


def loops(elf: Path, functions: set[str], objdump: str = "arm-none-eabi-objdump") -> list[str]:
    """Those of ``functions`` in ``elf`` whose control flow has a cycle (a loop), from the
    disassembly: each instruction falls through to the next unless it is an unconditional
    branch or a return outside an IT block, and a branch goes to its target. A jump table
    or a computed branch counts as a loop (it cannot be followed)."""
    proc = subprocess.run([objdump, "-d", "--no-show-raw-insn", str(elf)], capture_output=True,
                          text=True, check=True)  # fmt: skip
    bodies: dict[str, list[tuple[int, str, str]]] = {}
    name: str | None = None
    for line in proc.stdout.splitlines():
        fm = _FUNCTION.match(line)
        if fm:
            name = fm.group(2)
            bodies[name] = []
            continue
        im = _INSN.match(line)
        if im and name is not None:
            bodies[name].append((int(im.group(1), 16), im.group(2), im.group(3)))
    found = []
    for fn in sorted(functions):
        if _cyclic(bodies[fn]):
            found.append(fn)
    return found


def _cyclic(body: list[tuple[int, str, str]]) -> bool:
    addrs = [a for a, _, _ in body]
    succ: dict[int, list[int]] = {}
    in_it = 0
    for k, (addr, op, args) in enumerate(body):
        nxt = [addrs[k + 1]] if k + 1 < len(addrs) else []
        conditional = in_it > 0
        in_it = max(in_it - 1, 0)
        if op.startswith("it"):
            in_it = len(op) - 1  # it, itt, ite, ittt, ...: one to four instructions
        if op in ("tbb", "tbh") or (op.startswith(("mov", "ldr")) and args.startswith("pc")):
            return True
        m = _BRANCH.match(op)
        out = list(nxt)
        if m:
            tm = re.match(r"(?:r\d+, )?([0-9a-f]+) <", args)
            target = int(tm.group(1), 16) if tm else None
            unconditional = m.group(1) == "b" and m.group(2) in (None, "al") and not conditional
            out = [] if unconditional else list(nxt)
            if target is not None and target in succ.keys() | set(addrs):
                out.append(target)
        elif (op == "bx" and not conditional) or (op.startswith("pop") and "pc" in args
                                                   and not conditional):  # fmt: skip
            out = []
        succ[addr] = out
    state: dict[int, int] = {}
    for start in addrs:
        if start in state:
            continue
        stack = [(start, iter(succ[start]))]
        state[start] = 1
        while stack:
            node, it = stack[-1]
            nxt_node = next(it, None)
            if nxt_node is None:
                state[node] = 2
                stack.pop()
            elif state.get(nxt_node) == 1:
                return True
            elif nxt_node not in state:
                state[nxt_node] = 1
                stack.append((nxt_node, iter(succ[nxt_node])))
    return False
