#!/bin/sh
# Code size of one `ReversedPid<f32>` step on a Cortex-M4F/M7 (thumbv7em-none-eabihf), and a check
# that no double-precision soft-float (`__aeabi_d*`) is called on the f32 path.
#
#   controllers/size/measure.sh
#
# Needs the target (`rustup target add thumbv7em-none-eabihf`) and `llvm-nm`/`llvm-ar` (Debian's
# `llvm`; `arm-none-eabi-nm` from `binutils-arm-none-eabi` reads the object as well). Prints the
# step's own symbol, the crate's out-of-line helpers it calls (the exact law for rare samples
# and finiteness tests), their total, and every undefined symbol the object calls (the period's
# coefficients, libm's `expm1f` among them, are computed when the PID is built, not here).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
target_dir="$here/../../target/size"
cargo build --release --quiet --manifest-path "$here/Cargo.toml" \
    --target thumbv7em-none-eabihf --target-dir "$target_dir"
objects=$(mktemp -d)
trap 'rm -rf "$objects"' EXIT
(cd "$objects" && llvm-ar x "$target_dir/thumbv7em-none-eabihf/release/libstiction_controllers_size.rlib")
symbols=$(llvm-nm --size-sort --print-size --demangle --radix=d "$objects"/*.o)
echo "defined (size in bytes, symbol):"
echo "$symbols" | awk '$3 ~ /^[tT]$/ { printf "%6d  %s\n", $2, substr($0, index($0, $4)) }'
echo "$symbols" | awk '$3 ~ /^[tT]$/ { total += $2 }
    $4 ~ /reversed_pid_step_f32/ { step = $2 }
    END { printf "step %d bytes, with its helpers %d bytes\n", step, total }'
echo "undefined (called outside this crate):"
echo "$symbols" | awk '$1 == "U" { print "        " $2 }'
if echo "$symbols" | grep -q '__aeabi_d'; then
    echo "double-precision soft-float in the f32 path" >&2
    exit 1
fi
echo "no __aeabi_d* (double-precision soft-float) symbols"
