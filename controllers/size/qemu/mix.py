#!/usr/bin/env python3
"""The dynamic instruction mix of each law's round and the Cortex-M4 cycles it implies.

    python3 mix.py BINARY

BINARY is the `--features trace` build of this crate (one round of 1024 steps per law). QEMU runs
it one instruction per translation block (`-singlestep`) and logs every block it executes
(`-d exec,nochain`), filtered (`-dfilter`) to `main` and the functions the `run_*` functions
call, directly or not, so that the log is every instruction each round executed, in order.
`llvm-objdump -d` names each address's instruction; a control transfer is taken where the next
address executed is not the next in memory.

The cycles are an estimate from the Cortex-M4 Technical Reference Manual's instruction timings
(r0p1, tables 3-1 and 7-1): each instruction's issue cycles, without the FPU's or the bus's
stalls, which QEMU does not show. `low` pipelines a single load or store after another (1
cycle, not 2), folds IT and takes a branch's pipeline refill as 1 cycle; `high` costs every
single load or store 2 cycles, IT 1 and a refill 3.
"""

import collections
import re
import subprocess
import sys
import tempfile

FUNCTION = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSTRUCTION = re.compile(r"^\s+([0-9a-f]+):((?: [0-9a-f]{2})+)\s+\t(\S+)\s*(.*)$")
CONDITIONS = ("eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt",
              "gt", "le", "al")


def disassemble(binary):
    """{address: (mnemonic, operands, size)} and {function: (start, end)}."""
    text = subprocess.run(["llvm-objdump", "-d", binary], check=True,
                          capture_output=True, text=True).stdout
    instructions, functions, current = {}, {}, None
    for line in text.splitlines():
        if (m := FUNCTION.match(line)) and not m.group(2).startswith("$"):  # not a mapping symbol
            current = m.group(2)
            functions[current] = [int(m.group(1), 16), int(m.group(1), 16)]
        elif (m := INSTRUCTION.match(line)) and current is not None:
            address, raw, mnemonic, operands = m.groups()
            if mnemonic.startswith("."):  # a literal pool's data
                continue
            size = len(raw.split())
            instructions[int(address, 16)] = (mnemonic, operands.split("@")[0].strip(), size)
            functions[current][1] = int(address, 16) + size
    return instructions, {name: tuple(span) for name, span in functions.items()}


def base(mnemonic):
    """The mnemonic without width qualifier, data type or (outside IT itself) condition."""
    name = mnemonic.split(".")[0]
    if name.startswith("it"):
        return "it"
    for condition in CONDITIONS:
        if name.endswith(condition) and len(name) > len(condition):
            stem = name[: -len(condition)]
            if stem in ("b", "mov", "movs", "add", "adds", "sub", "subs", "ldr", "str", "vmov",
                        "vstr", "vldr", "orr", "and", "mvn", "cmp", "rsb", "eor", "lsl", "lsr",
                        "asr", "bic", "vmrs", "pop", "bx", "vmul", "vadd", "vsub", "vdiv", "vneg",
                        "vabs", "ldrb", "strb", "ldrh", "strh", "mla", "mul", "cmn", "tst",
                        "vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vcmp", "vcvt"):
                return stem
    return name


def registers(operands):
    """The registers of a register list `{r4, r5, ...}`, d-registers counting two words."""
    inside = operands[operands.find("{") + 1 : operands.find("}")]
    names = [r.strip() for r in inside.split(",") if r.strip()]
    words = 0
    for name in names:
        if "-" in name:
            first, last = (int(part.strip()[1:]) for part in name.split("-"))
            words += (last - first + 1) * (2 if name.strip().startswith("d") else 1)
        else:
            words += 2 if name.startswith("d") else 1
    return words, "pc" in names


SINGLE_MEMORY = {"ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "str", "strb", "strh", "vldr", "vstr"}
MULTIPLY_ACCUMULATE = {"vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms"}


def cycles(mnemonic, operands, taken, after_memory):
    """(class, low, high) issue cycles of one executed instruction."""
    name = base(mnemonic)
    refill = (1, 3) if taken else (0, 0)
    if name == "it":
        return "it", 0, 1
    if name in SINGLE_MEMORY:
        wide = name in ("vldr", "vstr") and operands.startswith("d")
        low = 1 if after_memory else 2
        return ("fp load/store" if name[0] == "v" else "load/store",
                low + wide + refill[0], 2 + wide + refill[1])
    if name in ("ldrd", "strd"):
        return "load/store", 3, 3
    if name in ("push", "pop", "vpush", "vpop") or name.startswith(("ldm", "stm", "vldm", "vstm")):
        words, pc = registers(operands)
        extra = refill if pc or taken else (0, 0)
        return "load/store multiple", 1 + words + extra[0], 1 + words + extra[1]
    if name in ("vdiv", "vsqrt"):
        return "fp divide/sqrt", 14, 14
    if name in MULTIPLY_ACCUMULATE:
        return "fp multiply-accumulate", 3, 3
    if name.startswith("v"):
        return "fp other", 1, 1
    if name in ("sdiv", "udiv"):
        return "integer divide", 2, 12
    if name in ("mla", "mls"):
        return "integer multiply", 2, 2
    if name in ("b", "bl", "blx", "bx", "cbz", "cbnz", "tbb", "tbh"):
        return ("branch taken" if taken else "branch not taken"), 1 + refill[0], 1 + refill[1]
    if taken:  # a data-processing write to pc
        return "branch taken", 1 + refill[0], 1 + refill[1]
    return "integer other", 1, 1


def callees(instructions, functions, roots):
    """The functions reachable from `roots` through direct calls and branches."""
    starts = {start: name for name, (start, _) in functions.items()}
    seen, todo = set(roots), list(roots)
    while todo:
        start, end = functions[todo.pop()]
        for address in range(start, end, 2):
            if address not in instructions:
                continue
            mnemonic, operands, _ = instructions[address]
            if base(mnemonic) in ("b", "bl", "cbz", "cbnz"):
                target = re.search(r"0x([0-9a-f]+)", operands)
                target_name = target and starts.get(int(target.group(1), 16))
                if target_name and target_name not in seen:
                    seen.add(target_name)
                    todo.append(target_name)
    return seen


def main(binary, steps=1024):
    instructions, functions = disassemble(binary)
    runs = {name: span for name, span in functions.items() if "stiction_controllers_qemu" in name
            and "run_" in name}
    main_span = next(span for name, span in functions.items() if "__cortex_m_rt_main" in name)
    logged = callees(instructions, functions, list(runs))
    spans = sorted({functions[name] for name in logged} | {main_span})
    dfilter = ",".join(f"{start:#x}..{end - 1:#x}" for start, end in spans)
    with tempfile.NamedTemporaryFile(suffix=".log") as log:
        subprocess.run(["timeout", "300", "qemu-system-arm", "-machine", "mps2-an386", "-cpu",
                        "cortex-m4", "-nographic", "-monitor", "none", "-semihosting-config",
                        "enable=on,target=native", "-icount", "shift=0", "-singlestep", "-d",
                        "exec,nochain", "-dfilter", dfilter, "-D", log.name, "-kernel", binary],
                       check=True, stdout=subprocess.DEVNULL)
        pcs = [int(line.split("[")[1].split("/")[1], 16)
               for line in open(log.name) if line.startswith("Trace")]
    entries = {start: name for name, (start, _) in runs.items()}
    window, trace = None, collections.defaultdict(list)
    for pc in pcs:
        if main_span[0] <= pc < main_span[1]:
            window = None
        elif pc in entries:
            window = entries[pc]
        if window:
            trace[window].append(pc)
    for name, path in trace.items():  # in the order they ran
        classes = collections.Counter()
        low = high = 0
        after_memory = False
        for pc, following in zip(path, path[1:] + [None]):
            mnemonic, operands, size = instructions[pc]
            taken = following is not None and following != pc + size
            kind, lo, hi = cycles(mnemonic, operands, taken, after_memory)
            after_memory = base(mnemonic) in SINGLE_MEMORY
            classes[kind] += 1
            low += lo
            high += hi
        law = re.search(r"(run_\w+?)17h", name).group(1)
        print(f"{law:<18} {len(path) / steps:6.1f} instructions per step traced, "
              f"Cortex-M4 estimate {low / steps:.0f} to {high / steps:.0f} cycles per step")
        print("    " + ", ".join(f"{kind} {count / steps:.1f}" for kind, count
                                 in classes.most_common() if count / steps >= 0.05))


if __name__ == "__main__":
    main(sys.argv[1])
