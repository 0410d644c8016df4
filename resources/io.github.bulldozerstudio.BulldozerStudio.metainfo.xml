<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<component type="desktop-application">
  <id>io.github.bulldozerstudio.BulldozerStudio</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>Bulldozer Studio</name>
  <summary>Draw maps and plan mobile-robot paths with the Bulldozer technique</summary>
  <description>
    <p>
      Bulldozer Studio plans paths for mobile robots with the Bulldozer technique: an artificial
      potential field over the whole map, cut into blocks, whose local minima are filled in until
      no trap remains, then a path planned block by block.
    </p>
    <p>Features:</p>
    <ul>
      <li>Draw and edit occupancy maps, place the start and the goal, and see the plan at once</li>
      <li>Open ROS map YAML files, image maps, Moving AI grid maps and its own scenario files</li>
      <li>Step through the fill of the traps and look at the potential field in 2-D and 3-D</li>
      <li>Simulate how a robot tracks the path, and send the path to a robot over MAVLink</li>
      <li>Compare with baseline planners from the command line (bulldozer)</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.bulldozerstudio.BulldozerStudio.desktop</launchable>
  <developer_name>Bulldozer Studio contributors</developer_name>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>path planning</keyword>
    <keyword>potential field</keyword>
  </keywords>
  <provides>
    <binary>bulldozer-studio</binary>
    <binary>bulldozer</binary>
    <binary>bulldozer-robot-sim</binary>
    <mediatype>application/x-bulldozer-scenario</mediatype>
    <mediatype>application/x-movingai-map</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17">
      <description>
        <p>The first release: the application, the command line and the robot simulator.</p>
      </description>
    </release>
  </releases>
</component>
