"""``python -m kmfbench.cli``."""

from kmfbench.cli import main

main()
