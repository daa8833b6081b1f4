"""python -m hexsil: the same as the `hexsil` command."""
import sys

from hexsil.cli import main

sys.exit(main())
