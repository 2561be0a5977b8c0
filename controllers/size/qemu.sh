#!/bin/sh
# Emulated instructions per controller step on a Cortex-M4F: builds `qemu/` (a no_std binary) for
# thumbv7em-none-eabihf and runs it on QEMU's MPS2 AN386 board (Cortex-M4 with FPU), which prints
# the instructions per step of `ReversedPid<f32>` and `Pid<f32>` (full configuration) and a plain
# `Pid<f32>` over semihosting.
#
#   controllers/size/qemu.sh          # instructions per step, by SysTick
#   controllers/size/qemu.sh --mix    # and each step's traced instruction mix and M4 cycles
#
# Needs `apt-get install qemu-system-arm` (Debian 12's QEMU 7.2 runs it) and the target
# (`rustup target add thumbv7em-none-eabihf`); the binary's crates (cortex-m-rt,
# cortex-m-semihosting) come from crates.io. A measurement, not a test: CI does not run it.
#
# What it counts: QEMU does not model the M4's timing. With `-icount shift=0` its virtual clock
# advances 1 ns per guest instruction, and SysTick, on the 25 MHz core clock, ticks every 40 of
# them (calibrated in the binary), so the numbers are emulated instructions per step (to 40
# instructions over the 10240 steps of a law), not cycles: on an M4 most instructions take one
# cycle, loads and stores two unless pipelined with a neighbour, a taken branch 2 to 4, VDIV 14.
# `--mix` then traces one round of each law instruction by instruction (`qemu/mix.py`, which
# needs python3 and `llvm-objdump`) and prints the dynamic mix and the cycles the M4's
# instruction timings give for it: an estimate without the FPU's and the bus's stalls.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
target_dir="$here/../../target/size-qemu"
if ! command -v qemu-system-arm >/dev/null; then
    echo "qemu-system-arm not found: apt-get install qemu-system-arm" >&2
    exit 1
fi
CARGO_BUILD_JOBS=${CARGO_BUILD_JOBS:-1} cargo build --release --quiet \
    --manifest-path "$here/qemu/Cargo.toml" --target thumbv7em-none-eabihf --target-dir "$target_dir"
binary="$target_dir/thumbv7em-none-eabihf/release/stiction-controllers-qemu"
# The binary ends QEMU through semihosting's exit (status 1 on a panic or a disabled FPU); a
# hang (a fault, which the default handler loops in) is cut after a minute.
timeout 60 qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic -monitor none \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "$binary"
if [ "${1:-}" = --mix ]; then
    trace_dir="$here/../../target/size-qemu-trace"
    CARGO_BUILD_JOBS=${CARGO_BUILD_JOBS:-1} cargo build --release --quiet --features trace \
        --manifest-path "$here/qemu/Cargo.toml" --target thumbv7em-none-eabihf \
        --target-dir "$trace_dir"
    echo "traced, one round of 1024 steps per law:"
    python3 "$here/qemu/mix.py" "$trace_dir/thumbv7em-none-eabihf/release/stiction-controllers-qemu"
fi
