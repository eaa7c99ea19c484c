"""`python -m agv_matrix`: see `agv_matrix.driver`."""

import sys

from agv_matrix.driver import main

sys.exit(main())
