<?xml version="1.0" encoding="UTF-8"?>
<!-- File types RailFlex opens: scenario files (JSON whose "format" is "railflex-scenario", docs/scenario.md)
     and reduced elastic bodies (.rfmodal, docs/rfmodal.md). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-railflex-scenario">
    <comment>RailFlex scenario</comment>
    <sub-class-of type="application/json"/>
    <magic priority="80">
      <match type="string" value="railflex-scenario" offset="0:256"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-railflex-modal">
    <comment>RailFlex reduced elastic body</comment>
    <glob pattern="*.rfmodal"/>
  </mime-type>
</mime-info>
