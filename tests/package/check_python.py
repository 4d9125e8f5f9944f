"""The installed Python module imports and runs M37 (run by check_package.cmake)."""
import sys

import dropgrid

result = dropgrid.run(dropgrid.read_model(sys.argv[1]))
assert result.complete, result.summary.get("failure")
assert dropgrid.__file__.startswith(sys.argv[2]), f"imported {dropgrid.__file__}, not the installed module"
print(f"python: the installed module ran M37, peak g of node 1 {result.peak_g(1):.4g}")
