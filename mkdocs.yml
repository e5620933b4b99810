site_name: landguide
site_description: Guidance that lands a UAV on a moving ground vehicle from a chosen azimuth and elevation
docs_dir: docs
site_dir: build/docs
strict: true
theme:
  name: mkdocs
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
# MkDocs 1.6: links to missing anchors, omitted pages and absolute links are warnings, so --strict fails on them
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - The law and the paper: law.md
  - The landing controller: controller.md
  - Flying it on ArduPilot: bridge.md
  - The SITL tests: sitl.md
  - The simulator: simulator.md
  - firmware_sim: firmware_sim.md
  - Measured results: results.md
  - Benchmarks: benchmarks.md
  - The tests: tests.md
  - Reference:
      - Parameters: reference/parameters.md
      - Result codes: reference/result-codes.md
