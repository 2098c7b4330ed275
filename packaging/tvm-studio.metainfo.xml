<?xml version="1.0" encoding="UTF-8"?>
<!-- Checked by `appstreamcli validate` (ctest: packaging.metainfo_valid). -->
<component type="desktop-application">
  <id>org.tvmstudio.TvmStudio</id>
  <name>TVM Studio</name>
  <summary>Track and edit time-varying mesh sequences</summary>
  <developer_name>TVM Studio developers</developer_name>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <description>
    <p>A workstation for 3D-scanned animations in which every frame is its own triangle mesh:
    it tracks volume elements through the sequence and carries an edit of one frame into every
    other frame.</p>
    <ul>
      <li>Plays a sequence frame by frame with its tracked centers</li>
      <li>Tracks a sequence that has no centers yet, resumable when interrupted</li>
      <li>Moves, rotates and scales centers with brushes and paints weights and locks, with the
      edit carried into every frame and one undo history</li>
      <li>Saves into a new folder beside the input, never over it</li>
    </ul>
    <p>The command-line tool tvm does the same headless: info, synth, track, edit and
    inspect.</p>
  </description>
  <launchable type="desktop-id">tvm-studio.desktop</launchable>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>mesh</keyword>
    <keyword>animation</keyword>
    <keyword>tracking</keyword>
    <keyword>3D scan</keyword>
  </keywords>
  <provides>
    <binary>tvm-studio</binary>
    <binary>tvm</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First version: the workstation and the command-line tool.</p>
      </description>
    </release>
  </releases>
</component>
