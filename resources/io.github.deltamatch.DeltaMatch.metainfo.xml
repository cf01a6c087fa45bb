<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright 2026 DeltaMatch developers -->
<component type="desktop-application">
  <id>io.github.deltamatch.DeltaMatch</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>DeltaMatch</name>
  <summary>Analyse dynamic pile tests by signal matching</summary>
  <developer_name>DeltaMatch developers</developer_name>
  <description>
    <p>
      DeltaMatch is a workstation for dynamic pile testing. From the force and acceleration measured at
      the pile head under a hammer blow it finds the soil resistance along the pile (static shear and
      damping, and where they act) and the static capacity, following F. Rausche's 1970 thesis
      "Soil Response from Dynamic Analysis and Measurements on Piles".
    </p>
    <p>Features:</p>
    <ul>
      <li>Force and velocity traces with the Measured, Reduced and Error Delta curves</li>
      <li>Automatic and thesis-routine signal matching on a lumped-mass pile model</li>
      <li>A resistance editor for fitting by inspection, with undo and live re-computation</li>
      <li>Simulated static load test and correlation with a field load test</li>
      <li>A model doctor that diagnoses what the soil model misses</li>
      <li>Projects with several blows, standard figures and PDF reports</li>
      <li>A command-line program, deltamatch-cli, for batch work without a display</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.deltamatch.DeltaMatch.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>pile</keyword>
    <keyword>signal matching</keyword>
    <keyword>CAPWAP</keyword>
    <keyword>geotechnical</keyword>
  </keywords>
  <provides>
    <binary>deltamatch</binary>
    <binary>deltamatch-cli</binary>
    <mediatype>application/x-deltamatch-project</mediatype>
    <mediatype>text/x-deltamatch-record</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-17">
      <description>
        <p>First packaged release: the workstation, the command-line program, a desktop entry, MIME types and manual pages.</p>
      </description>
    </release>
  </releases>
</component>
