<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.tvmstudio.TvmStudio</id>
  <name>TVM Studio</name>
  <summary>Track and edit time-varying mesh sequences</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <description>
    <p>A workstation for 3D-scanned animations in which every frame is its own triangle mesh:
    it tracks volume elements through the sequence and carries an edit of one frame into every
    other frame.</p>
  </description>
  <launchable type="desktop-id">tvm-studio.desktop</launchable>
</component>
