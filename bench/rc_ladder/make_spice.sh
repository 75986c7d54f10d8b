#!/usr/bin/env bash
# Writes the ngspice deck of the RC ladder benchmark (bench/README.md) to stdout.
#
# Usage: make_spice.sh N      (N = number of RC cells)
#
# The largest step is ngspice's default, min(tstep, tstop/50) = 0.1 ms; lifting
# it (tmax = 10m) changes nothing here: ngspice's truncation-error control
# takes ~305 instead of 315 time points.
#
# Tolerances (see bench/README.md for the mapping to IDA's rtol/atol):
# reltol = 1e-6 (relative, as IDA's rtol), vntol = 1e-6 V (absolute voltage,
# as IDA's atol on node voltages), abstol = 1e-12 A (absolute current; the
# ladder's currents are about 1 mA, so reltol decides). trtol is left at 7.
#
# Only v(n1) and v(nN) are saved, and v(n1) at 10 ms is reported by .measure,
# so no per-node output is ever written for large N.
set -euo pipefail
if [[ $# -ne 1 ]]; then
  echo "usage: make_spice.sh N" >&2
  exit 2
fi
cells=$1

cat <<DECK
* RC ladder, N = ${cells}: 1 V source, R = 1k from node k-1 to k, C = 1u from node k to ground
.options reltol=1e-6 abstol=1e-12 vntol=1e-6 acct
V1 n0 0 DC 1
DECK
awk -v n="${cells}" 'BEGIN {
  for (k = 1; k <= n; ++k) {
    printf "R%d n%d n%d 1k\n", k, k - 1, k
    printf "C%d n%d 0 1u\n", k, k
  }
}'
cat <<DECK
.save v(n1) v(n${cells})
.tran 0.1m 10m 0 uic
.measure tran v_first_10ms find v(n1) at=10m
.measure tran v_last_10ms find v(n${cells}) at=10m
.end
DECK
