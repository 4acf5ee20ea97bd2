#!/usr/bin/env bash
# Rewrites the README's variables table (between its variables:begin/end markers) from the
# variables table in src/variables.rs, via `wheelrail variables --markdown`. Run it after
# changing a variable; tests/cli.rs fails while the README is stale.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
table=$(cargo run --release --quiet --bin wheelrail -- variables --markdown)
TABLE="$table" python3 - <<'PY'
import os, re
path = "README.md"
text = open(path, encoding="utf-8").read()
begin = re.search(r"<!-- variables:begin[^\n]*-->\n", text)
end = text.find("<!-- variables:end -->")
assert begin and end > begin.end(), "README.md has no variables markers"
text = text[: begin.end()] + os.environ["TABLE"] + "\n" + text[end:]
open(path, "w", encoding="utf-8").write(text)
PY
echo "README.md variables table updated"
