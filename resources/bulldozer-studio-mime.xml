<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The file types of Bulldozer Studio that the shared MIME database does not know: its scenario
     file (planner/map/scenario_io.h, a YAML file that saveScenarioFile starts with the comment
     "# Bulldozer Studio scenario") and the Moving AI Lab grid benchmarks (planner/map/movingai_io.h:
     .map grids and .scen query lists). Installed as share/mime/packages/bulldozer-studio.xml.
     A name glob wins over magic in GIO and Qt, so a scenario is recognised by the name the
     application suggests (<map>_scenario.yaml) or, without a .yaml name, by its first line; any
     other .yaml stays application/x-yaml, which the desktop entry opens too. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-bulldozer-scenario">
    <comment>Bulldozer Studio scenario</comment>
    <comment xml:lang="de">Bulldozer-Studio-Szenario</comment>
    <sub-class-of type="application/x-yaml"/>
    <generic-icon name="text-x-generic"/>
    <magic priority="80">
      <match type="string" value="# Bulldozer Studio scenario" offset="0"/>
    </magic>
    <glob pattern="*_scenario.yaml"/>
    <glob pattern="*_scenario.yml"/>
  </mime-type>
  <mime-type type="application/x-movingai-map">
    <comment>Moving AI grid map</comment>
    <comment xml:lang="de">Moving-AI-Rasterkarte</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <magic priority="60">
      <match type="string" value="type octile" offset="0"/>
    </magic>
    <glob pattern="*.map"/>
  </mime-type>
  <mime-type type="application/x-movingai-scenario">
    <comment>Moving AI benchmark scenario</comment>
    <comment xml:lang="de">Moving-AI-Benchmarkszenario</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.scen"/>
  </mime-type>
</mime-info>
