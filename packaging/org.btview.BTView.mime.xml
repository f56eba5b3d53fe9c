<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-btview-volume">
    <comment>BTView Bézier-tetrahedron volume</comment>
    <comment xml:lang="de">BTView-Bézier-Tetraeder-Volumen</comment>
    <comment xml:lang="fr">Volume de tétraèdres de Bézier BTView</comment>
    <generic-icon name="org.btview.BTView"/>
    <magic priority="60">
      <match type="string" offset="0" value="\x89BTV\r\n\x1a\n"/>
    </magic>
    <glob pattern="*.btv"/>
  </mime-type>
</mime-info>
