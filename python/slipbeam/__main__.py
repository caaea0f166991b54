"""``python -m slipbeam``: the same command line as ``slipbeam``."""

from slipbeam.cli import main

main()
