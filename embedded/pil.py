"""Build and run the processor-in-the-loop harness (embedded/harness.c) in QEMU and on the host.

Targets (:data:`TARGETS`): ``m4f``, the Cortex-M4F of QEMU's ``mps2-an386`` in float;
``m7``, the Cortex-M7 of ``mps2-an500`` with its double-precision FPU, in double. Each
target's result is compared with the host build of the same ``real``.

Instructions are counted with QEMU's ``-icount`` (Debian's QEMU ships no TCG plugin such
as libinsn): the virtual clock advances ``2**ICOUNT_SHIFT`` ns per instruction executed,
and SysTick counts that clock, so the ticks over a step are its instructions times
:data:`TICKS_PER_INSTRUCTION`. The harness also counts an empty span (what the second
read adds) and a block of 1000 nops (which checks the constant);
:meth:`Result.instructions` converts.
"""

from __future__ import annotations

import shutil
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .trace import Trace, write_trace

__all__ = [
    "EMBEDDED",
    "ICOUNT_SHIFT",
    "QEMU_TIMEOUT",
    "SYSTICK_HZ",
    "TICKS_PER_INSTRUCTION",
    "TARGETS",
    "Result",
    "Target",
    "build",
    "missing_tools",
    "read_result",
    "run_host",
    "run_target",
]

EMBEDDED = Path(__file__).resolve().parent
ROOT = EMBEDDED.parent
ICOUNT_SHIFT = 10
"""2**10 ns of virtual time per instruction: SysTick's 25 MHz clock then counts 25.6 ticks
per instruction, so a count is exact to well under one instruction."""
SYSTICK_HZ = 25e6
"""SysTick's clock on QEMU's MPS2 boards: the 25 MHz system clock."""
TICKS_PER_INSTRUCTION = 2**ICOUNT_SHIFT * SYSTICK_HZ / 1e9
"""25.6: the ticks one instruction advances SysTick by under -icount (the harness's
calibration on 1000 nops is checked against it)."""
QEMU_TIMEOUT = 120.0
"""s: a run takes about a second; the bound only stops a hung emulator."""
BUILD_TIMEOUT = 600.0
"""s: every image and host harness from scratch takes well under a minute."""


@dataclass(frozen=True)
class Target:
    name: str
    machine: str
    cpu: str
    real: str
    """The C ``real`` of this target's build: its host comparison uses the same."""
    clock_hz: float
    """The CPU clock a 1 kHz loop's load is quoted for (a typical part of this core)."""


TARGETS: dict[str, Target] = {
    "m4f": Target("m4f", "mps2-an386", "Cortex-M4F", "float", 168e6),
    "m7": Target("m7", "mps2-an500", "Cortex-M7", "double", 400e6),
}


def missing_tools() -> list[str]:
    """What a PIL run needs that is missing: executables on PATH, and newlib (its libm for
    the M4F's hard-float ABI)."""
    need = ["arm-none-eabi-gcc", "qemu-system-arm", "make", "cc"]
    missing = [t for t in need if shutil.which(t) is None]
    if "arm-none-eabi-gcc" not in missing:
        flags = ["-mthumb", "-mcpu=cortex-m4", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
        proc = subprocess.run(["arm-none-eabi-gcc", *flags, "-print-file-name=libm.a"],
                              capture_output=True, text=True, check=False)  # fmt: skip
        if not Path(proc.stdout.strip()).is_absolute():
            missing.append("newlib (libm.a)")
    return missing


def build(build_dir: Path) -> None:
    """Every image and host harness (embedded/Makefile), incrementally."""
    cmd = ["make", "-C", str(EMBEDDED), f"BUILD={build_dir}", "-j2"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=BUILD_TIMEOUT,
                          check=False)  # fmt: skip
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-4000:]}{proc.stderr[-4000:]}")


@dataclass(frozen=True)
class Result:
    """A harness run: the init's status and stack, then per sample of the trace."""

    init_status: int
    state_bytes: int
    init_stack: int
    cal_empty: int
    cal_nops: int
    nops: int
    status: np.ndarray
    ticks: np.ndarray
    stack: np.ndarray
    u: np.ndarray
    dhat: np.ndarray
    ref: np.ndarray

    def instructions(self) -> np.ndarray:
        """Instructions of each step, the call and return included: its ticks less those
        of the empty span (the second read), over :data:`TICKS_PER_INSTRUCTION`, rounded."""
        span = self.ticks.astype(float) - self.cal_empty
        counts: np.ndarray = np.rint(span / TICKS_PER_INSTRUCTION)
        return counts.astype(int)


def read_result(path: Path) -> Result:
    data = path.read_bytes()
    if data[:4] != b"NHMR":
        raise ValueError(f"{path}: not a harness result (magic {data[:4]!r})")
    head = struct.unpack_from("<I I I I I I i I I I I I", data, 4)
    version, real_size, n_u, n_dhat, n_ref, n, init, size, empty, nops, n_nops, stack = head
    if version != 1:
        raise ValueError(f"{path}: result version {version}, this reader knows 1")
    dtype = {4: "<f4", 8: "<f8"}[real_size]
    rec = np.dtype([("status", "<i4"), ("ticks", "<u4"), ("stack", "<u4"),
                    ("u", dtype, (n_u,)), ("dhat", dtype, (n_dhat,)),
                    ("ref", dtype, (n_ref,))])  # fmt: skip
    offset = 4 + 4 * len(head)
    count = (len(data) - offset) // rec.itemsize
    if init == 0 and count != n:
        raise ValueError(f"{path}: {count} records of {n}: the run stopped early")
    body = np.frombuffer(data, dtype=rec, count=count, offset=offset)
    return Result(init, size, stack, empty, nops, n_nops, body["status"].copy(),
                  body["ticks"].copy(), body["stack"].copy(), body["u"].copy(),
                  body["dhat"].copy(), body["ref"].copy())  # fmt: skip


def _prepare(trace: Trace, work: Path) -> Path:
    work.mkdir(parents=True, exist_ok=True)
    out = work / "result.bin"
    if out.exists():
        out.unlink()
    write_trace(trace, work / "trace.bin")
    return out


def run_target(target: str, prefix: str, trace: Trace, build_dir: Path, work: Path) -> Result:
    """``prefix``'s image on ``target`` in QEMU over ``trace``; the run's files in ``work``."""
    t = TARGETS[target]
    out = _prepare(trace, work)
    elf = build_dir / target / f"{prefix}.elf"
    cmd = ["qemu-system-arm", "-machine", t.machine, "-nographic", "-monitor", "none",
           "-serial", "none", "-semihosting-config", "enable=on,target=native",
           "-icount", f"shift={ICOUNT_SHIFT},align=off,sleep=off", "-kernel", str(elf)]  # fmt: skip
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=QEMU_TIMEOUT,
                          check=False)  # fmt: skip
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}")
    return read_result(out)


def run_host(real: str, prefix: str, trace: Trace, build_dir: Path, work: Path) -> Result:
    """``prefix``'s host harness of ``real`` over ``trace``."""
    out = _prepare(trace, work)
    exe = build_dir / f"host-{real}" / prefix
    cmd = [str(exe), str(work / "trace.bin"), str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=QEMU_TIMEOUT, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stderr}")
    return read_result(out)
