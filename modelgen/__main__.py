"""python -m modelgen"""

from .cli import main

main()
