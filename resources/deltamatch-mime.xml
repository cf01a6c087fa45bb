<?xml version="1.0" encoding="UTF-8"?>
<!-- shared-mime-info types of DeltaMatch: projects (JSON) and deltamatch-record CSV files. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-deltamatch-project">
    <comment>DeltaMatch project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.dmproj"/>
  </mime-type>
  <mime-type type="text/x-deltamatch-record">
    <comment>DeltaMatch pile test record</comment>
    <sub-class-of type="text/csv"/>
    <magic priority="80">
      <match type="string" value="# deltamatch-record" offset="0"/>
    </magic>
  </mime-type>
</mime-info>
