#!/usr/bin/env bash
# Runs a firmware image on QEMU's mps2-an386 with JOB fed to its UART and the UART's output in
# REPLY: scripts/qemu-fw.sh FIRMWARE.elf JOB REPLY. -icount shift=0 makes the virtual clock
# count one nanosecond per instruction (the firmware times itself on it); semihosting carries
# its exit status. At most $BURIN_MCU_TIMEOUT seconds (default 1200). Exit status: QEMU's.
set -uo pipefail
[ $# -eq 3 ] || { echo "usage: scripts/qemu-fw.sh FIRMWARE.elf JOB REPLY" >&2; exit 2; }
timeout "${BURIN_MCU_TIMEOUT:-1200}" qemu-system-arm -M mps2-an386 -kernel "$1" \
  -display none -monitor none -icount shift=0 \
  -semihosting-config enable=on,target=native \
  -chardev stdio,id=uart,signal=off -serial chardev:uart <"$2" >"$3"
rc=$?
if [ $rc -eq 124 ]; then echo "qemu-fw.sh: QEMU still running after ${BURIN_MCU_TIMEOUT:-1200} s, stopped" >&2; fi
exit $rc
