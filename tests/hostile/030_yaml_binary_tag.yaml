name: msd
description: !!binary aGVsbG8=
