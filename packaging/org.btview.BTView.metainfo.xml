<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.btview.BTView</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>BTView</name>
  <summary>Explore high-quality isosurfaces of CT and MR scans</summary>
  <summary xml:lang="de">Hochwertige Isoflächen von CT- und MR-Aufnahmen erkunden</summary>
  <summary xml:lang="fr">Explorer des isosurfaces de haute qualité d'examens TDM et IRM</summary>
  <description>
    <p>
      BTView is a workstation for exploring the isosurfaces of medical scans: skin and bone of a
      CT, structures of an MR. It reconstructs the scan with a smooth cubic filter (B-spline,
      Catmull-Rom or Gaussian) represented exactly as Bézier tetrahedra, and draws each
      isosurface by intersecting every view ray with the cubic exactly on the GPU, so that
      surfaces stay smooth at any zoom.
    </p>
    <ul>
      <li>Opens DICOM folders (JPEG, JPEG-LS and RLE compressed too), NRRD, MetaImage, NIfTI and raw files</li>
      <li>Up to four isosurfaces at once, such as translucent skin over opaque bone</li>
      <li>Side-by-side comparison of reconstruction filters, with a marching-cubes reference</li>
      <li>Screenshots up to 4096×4096 and mesh export to STL, PLY and OBJ</li>
      <li>English, German and French</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.btview.BTView.desktop</launchable>
  <url type="homepage">https://btview.example.org</url>
  <url type="bugtracker">https://btview.example.org/issues</url>
  <developer_name>The BTView developers</developer_name>
  <screenshots>
    <screenshot type="default">
      <caption>Translucent skin over bone of a head CT</caption>
      <image>https://btview.example.org/docs/images/btview-head.png</image>
    </screenshot>
    <screenshot>
      <caption>Four reconstruction filters side by side</caption>
      <image>https://btview.example.org/docs/images/btview-filters-2x2.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>btview</binary>
    <binary>btvol</binary>
    <mediatype>application/x-btview-volume</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <keywords>
    <keyword>DICOM</keyword>
    <keyword>CT</keyword>
    <keyword>MRI</keyword>
    <keyword>isosurface</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-13">
      <description>
        <p>First release: scan import, the Bézier-tetrahedron renderer and the workstation.</p>
      </description>
    </release>
  </releases>
</component>
