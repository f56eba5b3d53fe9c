#!/bin/sh
# Runs a ThreadSanitizer-built test without address-space randomisation where the kernel lets
# us (setarch -R): gcc 12's ThreadSanitizer cannot map its shadow memory under the high mmap
# randomisation of some newer kernels ("unexpected memory mapping"). Elsewhere it runs as is.
if command -v setarch >/dev/null 2>&1 && setarch "$(uname -m)" -R true 2>/dev/null; then
  exec setarch "$(uname -m)" -R "$@"
fi
exec "$@"
