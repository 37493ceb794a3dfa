import sys

from spanmorph_runner.cli import main

sys.exit(main())
