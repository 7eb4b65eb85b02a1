#!/usr/bin/env bash
# Each kernel object (one per method and ISA) must share no inline (weak)
# function with the rest of the library and run no static initialiser:
# otherwise the linker may hand an SSE2-only CPU a copy compiled for AVX-512
# (docs/ARCHITECTURE.md). Shared data is harmless (the constexpr scheme
# coefficients are the same bytes for every ISA); only code is checked.
# Arguments: the kernel object files, each in a folder named after its ISA's
# namespace (.../isa_avx512/rk4.cpp.o, see cmake/swarmprop_kernels.cmake);
# anything else (the precompiled header CMake lists with them) is skipped.
set -euo pipefail
status=0
checked=0
for object in "$@"; do
  [[ "$object" == *.o ]] || continue
  isa=$(basename "$(dirname "$object")")   # isa_avx512 ...
  shared=$(readelf -sW -C "$object" | awk '$4 == "FUNC" && ($5 == "WEAK" || $5 == "UNIQUE")' |
           grep -v "::${isa}::" | grep -v "__gxx_personality" || true)
  if [ -n "$shared" ]; then
    echo "$object: weak functions outside namespace ${isa}:"; echo "$shared"; status=1
  fi
  if readelf -S "$object" | grep -q init_array; then
    echo "$object: has a static initialiser (.init_array)"; status=1
  fi
  checked=$((checked + 1))
done
[ $checked -gt 0 ] || { echo "no kernel objects given"; exit 1; }
[ $status -eq 0 ] && echo "kernel objects isolated: $checked"
exit $status
