<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.railflex.RailFlex</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-2.0-or-later</project_license>
  <name>RailFlex</name>
  <summary>Railway vehicles with elastic wheelsets on elastic track</summary>
  <description>
    <p>
      RailFlex simulates railway vehicles whose wheelsets are elastic bodies (Craig-Bampton modes from a
      built-in FE model or imported from ANSYS, NASTRAN, Abaqus, CalculiX or UNV files) rolling on real
      wheel and rail profiles with multipoint Kik-Piotrowski and FASTSIM contact, on rigid or elastic track
      with curves and irregularities.
    </p>
  </description>
  <launchable type="desktop-id">railflex.desktop</launchable>
  <provides>
    <binary>railflex</binary>
    <binary>railflex-gui</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
</component>
