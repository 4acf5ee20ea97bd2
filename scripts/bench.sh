#!/usr/bin/env bash
# Performance figures the README quotes: criterion benchmarks (one internal step at three track
# sizes, moving contact, a whole 1 s paper case) and the whole-run timing table.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo bench --bench step "$@"
cargo run --release --example timing
