<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>btv</name>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="534"/>
        <source>marching cubes: the reference needs the original scan, not a converted .btv file</source>
        <translation>Marching Cubes: die Referenz braucht die ursprüngliche Aufnahme, keine umgewandelte .btv-Datei</translation>
    </message>
</context>
<context>
    <name>btview::AboutDialog</name>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="11"/>
        <source>BTView %1
Qt %2 (built with %3)
VTK %4
DCMTK %5
OpenGL: %6</source>
        <translation>BTView %1
Qt %2 (gebaut mit %3)
VTK %4
DCMTK %5
OpenGL: %6</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="14"/>
        <source>not initialised yet</source>
        <translation>noch nicht initialisiert</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="18"/>
        <source>About BTView</source>
        <translation>Über BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="21"/>
        <source>&lt;h3&gt;BTView&lt;/h3&gt;&lt;p&gt;Exact isosurfaces of CT and MR scans through Bézier-tetrahedron volumes.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;BTView&lt;/h3&gt;&lt;p&gt;Exakte Isoflächen von CT- und MR-Aufnahmen mit Bézier-Tetraeder-Volumen.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>btview::ClipDialog</name>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="23"/>
        <source>Clipping</source>
        <translation>Zuschnitt</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="26"/>
        <source>Crop box (patient LPS, mm)</source>
        <translation>Zuschnittquader (Patient LPS, mm)</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="28"/>
        <source>Keep only the box</source>
        <translation>Nur den Quader behalten</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>x (R → L):</source>
        <translation>x (R → L):</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>y (A → P):</source>
        <translation>y (A → P):</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>z (I → S):</source>
        <translation>z (I → S):</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="51"/>
        <source>Clip plane</source>
        <translation>Schnittebene</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="53"/>
        <source>Cut away the side towards the viewer</source>
        <translation>Die Seite zum Betrachter hin wegschneiden</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="55"/>
        <source>&amp;Facing the View</source>
        <translation>&amp;Zur Ansicht gewandt</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="63"/>
        <source>Along its normal:</source>
        <translation>Entlang ihrer Normalen:</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="84"/>
        <source>Fill the cuts with the scan&apos;s values (the slices&apos; window)</source>
        <translation>Schnittflächen mit den Werten des Scans füllen (Fenster der Schichten)</translation>
    </message>
</context>
<context>
    <name>btview::CommandLine</name>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="132"/>
        <source>Who draws the exact isosurfaces: gl (the GPU, the default), cpu (the CPU ray caster) or auto (the CPU on software OpenGL).</source>
        <translation>Wer die exakten Isoflächen zeichnet: gl (die GPU, Standard), cpu (der CPU-Raycaster) oder auto (die CPU bei Software-OpenGL).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="251"/>
        <source>--backend takes gl, cpu or auto, not &apos;%1&apos;</source>
        <translation>--backend erwartet gl, cpu oder auto, nicht &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="273"/>
        <source>--iso takes VALUE[:COLOR[:OPACITY]], not &apos;%1&apos;</source>
        <translation>--iso erwartet WERT[:FARBE[:DECKKRAFT]], nicht „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="286"/>
        <source>--size takes WxH (1..16384), not &apos;%1&apos;</source>
        <translation>--size erwartet BxH (1..16384), nicht „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="292"/>
        <source>--view takes anterior, posterior, left, right, superior or inferior</source>
        <translation>--view erwartet anterior, posterior, left, right, superior oder inferior</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="309"/>
        <source>--zoom takes a factor between 0.05 and 50, not &apos;%1&apos;</source>
        <translation>--zoom erwartet einen Faktor zwischen 0,05 und 50, nicht „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="232"/>
        <source>unknown option &apos;%1&apos;</source>
        <translation>unbekannte Option „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="57"/>
        <source>Open the bundled sample scan.</source>
        <translation>Die mitgelieferte Beispielaufnahme öffnen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="59"/>
        <source>DICOM series (1-based index or UID).</source>
        <translation>DICOM-Serie (Index ab 1 oder UID).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="63"/>
        <source>Filter (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7), optionally with partition and continuity.</source>
        <translation>Filter (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7), optional mit Zerlegung und Stetigkeit.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="67"/>
        <source>freudenthal, face-divided or face-centered.</source>
        <translation>freudenthal, face-divided oder face-centered.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="69"/>
        <source>c0, c1 or c1-soft.</source>
        <translation>c0, c1 oder c1-soft.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="72"/>
        <source>Up to 4 isosurfaces: --iso 500:skin:0.3 1150 (COLOR is skin, bone, a name or #rrggbb).</source>
        <translation>Bis zu 4 Isoflächen: --iso 500:skin:0.3 1150 (FARBE ist skin, bone, ein Name oder #rrggbb).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="77"/>
        <source>Views side by side; mpr: the axial, sagittal and coronal slices beside the 3D view; slice: the axial slice beside the 3D view; compare: the axial slice&apos;s samples and its BT reconstruction beside the 3D view.</source>
        <translation>Ansichten nebeneinander; mpr: die axiale, sagittale und koronale Schicht neben der 3D-Ansicht; slice: die axiale Schicht neben der 3D-Ansicht; compare: die Messwerte der axialen Schicht und ihre BT-Rekonstruktion neben der 3D-Ansicht.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="83"/>
        <source>The cursor at the patient point X Y Z (LPS, mm): the slices go through it.</source>
        <translation>Der Cursor am Patientenpunkt X Y Z (LPS, mm): die Schichten gehen durch ihn.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="87"/>
        <source>Restore a saved session (its scan, views, slices, window and cursor).</source>
        <translation>Eine gespeicherte Sitzung wiederherstellen (Aufnahme, Ansichten, Schichten, Fenster und Cursor).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="91"/>
        <source>Keep the box X0 X1 Y0 Y1 Z0 Z1 (patient LPS, mm) of the volume: the surfaces end exactly at its faces.</source>
        <translation>Den Quader X0 X1 Y0 Y1 Z0 Z1 (Patient LPS, mm) des Volumens behalten: die Flächen enden genau an seinen Seiten.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="96"/>
        <source>Keep the half-space NX x + NY y + NZ z &lt;= D (patient LPS, mm).</source>
        <translation>Den Halbraum NX x + NY y + NZ z &lt;= D (Patient LPS, mm) behalten.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="100"/>
        <source>Fill the cuts of --clip-box and --clip-plane with the scan&apos;s values, under the slices&apos; window.</source>
        <translation>Die Schnittflächen von --clip-box und --clip-plane mit den Werten des Scans füllen, im Fenster der Schichten.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="104"/>
        <source>The slices&apos; window: WIDTH/LEVEL (400/40) or a preset (series, abdomen, brain, bone, lung; histogram for MR).</source>
        <translation>Das Fenster der Schichten: BREITE/LAGE (400/40) oder eine Vorgabe (series, abdomen, brain, bone, lung; histogram für MR).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="109"/>
        <source>One filter per view of the layout; &quot;mc&quot; is the marching-cubes reference (VTK flying edges of the scan).</source>
        <translation>Ein Filter je Ansicht des Layouts; &quot;mc&quot; ist die Marching-Cubes-Referenz (VTK Flying Edges der Aufnahme).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="113"/>
        <source>anterior, posterior, left, right, superior or inferior.</source>
        <translation>anterior, posterior, left, right, superior oder inferior.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="117"/>
        <source>Turn the view about the image&apos;s up axis.</source>
        <translation>Die Ansicht um die Hochachse des Bildes drehen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="120"/>
        <source>Turn the view about the image&apos;s right axis.</source>
        <translation>Die Ansicht um die Querachse des Bildes drehen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="123"/>
        <source>Magnify the standard framing (0.05 to 50).</source>
        <translation>Den Standardausschnitt vergrößern (0,05 bis 50).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="127"/>
        <source>Perspective projection (default: orthographic).</source>
        <translation>Perspektivische Projektion (Standard: orthografisch).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="129"/>
        <source>Phong shading (default: Gooch cool-to-warm).</source>
        <translation>Phong-Schattierung (Standard: Gooch kalt-warm).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="137"/>
        <source>Batch mode: render offscreen, write the PNG and exit (no window).</source>
        <translation>Stapelbetrieb: ohne Fenster rendern, das PNG schreiben und beenden.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="141"/>
        <source>Batch mode: also write the picture as a DICOM Secondary Capture of the scan&apos;s patient and study.</source>
        <translation>Stapelbetrieb: das Bild auch als DICOM Secondary Capture mit Patient und Studie der Aufnahme schreiben.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="146"/>
        <source>Batch mode: send the Secondary Capture (next to the PNG unless --secondary-capture names it) to a PACS by C-STORE.</source>
        <translation>Stapelbetrieb: das Secondary Capture (neben dem PNG, sofern --secondary-capture keinen Namen gibt) per C-STORE an ein PACS senden.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="150"/>
        <source>Batch mode: image size (default 800x600, up to 16384x16384).</source>
        <translation>Stapelbetrieb: Bildgröße (Standard 800x600, bis 16384x16384).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="154"/>
        <source>Batch mode: transparent background.</source>
        <translation>Stapelbetrieb: transparenter Hintergrund.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="157"/>
        <source>For a scan whose file gives no orientation: the patient directions of its x, y and z axes, such as LPI (x left, y back, z down).</source>
        <translation>Für eine Aufnahme, deren Datei keine Orientierung angibt: die Patientenrichtungen ihrer x-, y- und z-Achse, etwa LPI (x nach links, y nach hinten, z nach unten).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="162"/>
        <source>Batch mode: leave out the orientation letters and the captions.</source>
        <translation>Stapelmodus: die Orientierungsbuchstaben und die Beschriftungen weglassen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="165"/>
        <source>BTView: isosurfaces of CT and MR scans.</source>
        <translation>BTView: Isoflächen von CT- und MR-Aufnahmen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="171"/>
        <source>A scan: DICOM folder or file, NRRD, MHD, NIfTI, SLC or .btv.</source>
        <translation>Eine Aufnahme: DICOM-Ordner oder -Datei, NRRD, MHD, NIfTI, SLC oder .btv.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="247"/>
        <source>--secondary-capture and --send go with --screenshot</source>
        <translation>--secondary-capture und --send gehören zu --screenshot</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="256"/>
        <source>--orientation: %1</source>
        <translation>--orientation: %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="261"/>
        <source>only one scan can be given, not &apos;%1&apos; and &apos;%2&apos;</source>
        <translation>nur eine Aufnahme ist möglich, nicht „%1“ und „%2“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="266"/>
        <source>only one scan can be given, not --sample and &apos;%1&apos;</source>
        <translation>nur eine Aufnahme ist möglich, nicht --sample und &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="277"/>
        <source>at most %1 isosurfaces</source>
        <translation>höchstens %1 Isoflächen</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="302"/>
        <source>--%1 takes degrees, not &apos;%2&apos;</source>
        <translation>--%1 erwartet Grad, nicht &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="315"/>
        <source>--layout takes 1, 1x2, 2x2, mpr, slice or compare, not &apos;%1&apos;</source>
        <translation>--layout nimmt 1, 1x2, 2x2, mpr, slice oder compare, nicht &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="325"/>
        <source>--cursor takes X Y Z in mm, not &apos;%1&apos;</source>
        <translation>--cursor erwartet X Y Z in mm, nicht „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="343"/>
        <source>--clip-box and --clip-plane take numbers (mm)</source>
        <translation>--clip-box und --clip-plane erwarten Zahlen (mm)</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="358"/>
        <source>unknown partition &apos;%1&apos;</source>
        <translation>unbekannte Zerlegung „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="364"/>
        <source>unknown continuity &apos;%1&apos;</source>
        <translation>unbekannte Stetigkeit „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="371"/>
        <source>unknown filter &apos;%1&apos;</source>
        <translation>unbekannter Filter „%1“</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="383"/>
        <source>unknown filter &apos;%1&apos; in --filters</source>
        <translation>unbekannter Filter „%1“ in --filters</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="387"/>
        <source>--filters takes at most 4 filters</source>
        <translation>--filters nimmt höchstens 4 Filter</translation>
    </message>
</context>
<context>
    <name>btview::Compositor</name>
    <message>
        <location filename="../app/workstation/Compositor.cpp" line="93"/>
        <source>Marching cubes (VTK flying edges)</source>
        <translation>Marching Cubes (VTK Flying Edges)</translation>
    </message>
</context>
<context>
    <name>btview::ControlPanel</name>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="143"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="172"/>
        <source>Reconstruction filter</source>
        <translation>Rekonstruktionsfilter</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="173"/>
        <source>&amp;Filter:</source>
        <translation>&amp;Filter:</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="175"/>
        <source>&amp;Partition:</source>
        <translation>&amp;Zerlegung:</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="177"/>
        <source>&amp;Continuity:</source>
        <translation>&amp;Stetigkeit:</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="179"/>
        <source>Isosurfaces</source>
        <translation>Isoflächen</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="182"/>
        <source>Visible, value, colour, opacity</source>
        <translation>Sichtbar, Wert, Farbe, Deckkraft</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="184"/>
        <source>Choose the colour</source>
        <translation>Farbe wählen</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="185"/>
        <source>Opacity</source>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="186"/>
        <source>Isovalue</source>
        <translation>Isowert</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="188"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="189"/>
        <source>&amp;Lighting:</source>
        <translation>&amp;Beleuchtung:</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="191"/>
        <source>Gooch (cool to warm)</source>
        <translation>Gooch (kalt nach warm)</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="192"/>
        <source>Phong</source>
        <translation>Phong</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="193"/>
        <source>Perspective projection</source>
        <translation>Perspektivische Projektion</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="194"/>
        <source>Marching-cubes reference (VTK flying edges of the scan)</source>
        <translation>Marching-Cubes-Referenz (VTK Flying Edges der Aufnahme)</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="195"/>
        <source>Shows the isosurface of the trilinear scan, as conventional viewers extract it, for comparison with the BT volume</source>
        <translation>Zeigt die Isofläche der trilinear interpolierten Aufnahme, wie herkömmliche Betrachter sie extrahieren, zum Vergleich mit dem BT-Volumen</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="299"/>
        <source>Surface colour</source>
        <translation>Flächenfarbe</translation>
    </message>
</context>
<context>
    <name>btview::Converter</name>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="98"/>
        <source>Converting %1…</source>
        <translation>%1 wird umgewandelt…</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="99"/>
        <source>Opening %1…</source>
        <translation>%1 wird geöffnet…</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="157"/>
        <source>Reading %1</source>
        <translation>%1 wird gelesen</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="185"/>
        <source>Cropping</source>
        <translation>Zuschneiden</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="210"/>
        <source>Reading slice %1 of %2</source>
        <translation>Schicht %1 von %2 wird gelesen</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="222"/>
        <source>Reading %1 (%2 %)</source>
        <translation>%1 wird gelesen (%2 %)</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="293"/>
        <source>Planning the conversion</source>
        <translation>Konvertierung wird geplant</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="200"/>
        <location filename="../app/workstation/Converter.cpp" line="248"/>
        <source>Measuring the value range</source>
        <translation>Wertebereich wird bestimmt</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="388"/>
        <source>Converting with %1 (%2 of %3)</source>
        <translation>Umwandlung mit %1 (%2 von %3)</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="392"/>
        <source>Converting with %1</source>
        <translation>Umwandlung mit %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="420"/>
        <source>%1: %2 %</source>
        <translation>%1: %2 %</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="444"/>
        <source>Uploading to the GPU</source>
        <translation>Übertragung zur GPU</translation>
    </message>
</context>
<context>
    <name>btview::FilterChoice</name>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="49"/>
        <source>Freudenthal</source>
        <translation>Freudenthal</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="52"/>
        <source>face-divided</source>
        <translation>flächengeteilt</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="55"/>
        <source>face-centred</source>
        <translation>flächenzentriert</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="58"/>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="64"/>
        <source>Cubic B-spline</source>
        <translation>Kubischer B-Spline</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="66"/>
        <source>Catmull-Rom</source>
        <translation>Catmull-Rom</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="68"/>
        <source>Gaussian σ 0.5</source>
        <translation>Gauß σ 0,5</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="70"/>
        <source>Gaussian σ 0.6</source>
        <translation>Gauß σ 0,6</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="72"/>
        <source>Gaussian σ 0.7</source>
        <translation>Gauß σ 0,7</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="80"/>
        <source>Freudenthal (6 per voxel)</source>
        <translation>Freudenthal (6 je Voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="82"/>
        <source>Face-divided (12 per voxel)</source>
        <translation>Flächengeteilt (12 je Voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="84"/>
        <source>Face-centred (24 per voxel)</source>
        <translation>Flächenzentriert (24 je Voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="92"/>
        <source>C0</source>
        <translation>C0</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="94"/>
        <source>C1 (exact)</source>
        <translation>C1 (exakt)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="96"/>
        <source>C1 (soft)</source>
        <translation>C1 (weich)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="104"/>
        <source>Smooth surfaces with little noise, but fine detail is slightly blurred.</source>
        <translation>Glatte Flächen mit wenig Rauschen, feine Details werden aber leicht unscharf.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="106"/>
        <source>Interpolates the samples: sharpest detail, with slight ringing at edges.</source>
        <translation>Interpoliert die Abtastwerte: schärfste Details, mit leichtem Überschwingen an Kanten.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="108"/>
        <source>The sharpest Gaussian; the hardest to fit, so its fit error is the largest.</source>
        <translation>Der schärfste Gauß-Filter; am schwersten anzupassen, daher mit dem größten Anpassungsfehler.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="110"/>
        <source>A balance between sharpness and smoothing.</source>
        <translation>Ein Ausgleich zwischen Schärfe und Glättung.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="112"/>
        <source>The smoothest surfaces and the lowest fit error; small structures fade.</source>
        <translation>Die glattesten Flächen und der kleinste Anpassungsfehler; kleine Strukturen verblassen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="120"/>
        <source>Fewest tetrahedra: fastest and smallest, but the largest fit error.</source>
        <translation>Die wenigsten Tetraeder: am schnellsten und kleinsten, aber mit dem größten Anpassungsfehler.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="122"/>
        <source>Twice the tetrahedra of Freudenthal, with a clearly smaller fit error.</source>
        <translation>Doppelt so viele Tetraeder wie Freudenthal, mit deutlich kleinerem Anpassungsfehler.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="124"/>
        <source>The most accurate fit, and the only one with exact C1; four times the memory.</source>
        <translation>Die genaueste Anpassung und die einzige mit exaktem C1; viermal so viel Speicher.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="132"/>
        <source>Continuous values; normals may crease slightly between tetrahedra.</source>
        <translation>Stetige Werte; die Normalen können zwischen Tetraedern leicht knicken.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="134"/>
        <source>Smooth normals everywhere, exactly; needs the face-centred partition.</source>
        <translation>Überall exakt glatte Normalen; erfordert die flächenzentrierte Zerlegung.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="136"/>
        <source>Nearly smooth normals on every partition, at a small cost in accuracy.</source>
        <translation>Nahezu glatte Normalen auf jeder Zerlegung, bei etwas geringerer Genauigkeit.</translation>
    </message>
</context>
<context>
    <name>btview::FilterPlanner</name>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="52"/>
        <source>%1 on the GPU, which holds %2</source>
        <translation>%1 auf der GPU, die %2 fasst</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="55"/>
        <source>%1 of memory, beyond its share of %2</source>
        <translation>%1 Speicher, mehr als ihr Anteil von %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="59"/>
        <source>%1 of weights, above the %2 the CPU ray caster converts whole</source>
        <translation>%1 Gewichte, mehr als die %2, die der CPU-Raycaster ganz konvertiert</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="64"/>
        <source>%1 on demand</source>
        <translation>%1 bei Bedarf</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="65"/>
        <source>%1 whole</source>
        <translation>%1 ganz</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="66"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="68"/>
        <source>and</source>
        <translation>und</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="76"/>
        <source>%1 MiB</source>
        <translation>%1 MiB</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="93"/>
        <source>the CPU ray caster</source>
        <translation>den CPU-Raycaster</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="93"/>
        <source>the GPU</source>
        <translation>die GPU</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="96"/>
        <source>The scan (%1 samples) is too large even on demand for the isosurfaces at %2, drawn by %3: %4. Crop the scan, or use fewer isosurfaces.</source>
        <translation>Der Scan (%1 Abtastwerte) ist selbst bei Bedarf zu groß für die Isoflächen bei %2, gezeichnet durch %3: %4. Beschneiden Sie den Scan oder verwenden Sie weniger Isoflächen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="100"/>
        <source>The scan (%1 samples) is too large for the %2 partition, drawn by %3: %4. Choose a partition that fits; the view keeps what it shows.</source>
        <translation>Der Scan (%1 Abtastwerte) ist zu groß für die Partition %2, gezeichnet durch %3: %4. Wählen Sie eine passende Partition; die Ansicht behält, was sie zeigt.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="104"/>
        <source>The scan (%1 samples) is too large to convert whole with any partition, drawn by %2: %3. Crop the scan, or open a subset of its slices.</source>
        <translation>Der Scan (%1 Abtastwerte) ist mit keiner Partition ganz konvertierbar, gezeichnet durch %2: %3. Beschneiden Sie den Scan oder öffnen Sie einen Teil seiner Schichten.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="116"/>
        <source>Converting %1 on demand for %2: %3 % of its bricks, those the isosurfaces at %4 can meet (about %5 of weights, %6 of memory). Another isovalue converts its bricks when you set it.</source>
        <translation>%1 wird bei Bedarf für %2 konvertiert: %3 % der Bricks, die die Isoflächen bei %4 treffen können (etwa %5 Gewichte, %6 Speicher). Ein anderer Isowert konvertiert seine Bricks, wenn Sie ihn setzen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="122"/>
        <source>The scan (%1 samples) is too large for the %2 partition, drawn by %3. Using %4 instead (%5 of weights).</source>
        <translation>Der Scan (%1 Abtastwerte) ist zu groß für die Partition %2, gezeichnet durch %3. Stattdessen wird %4 verwendet (%5 Gewichte).</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="128"/>
        <source>Passed over: %1.</source>
        <translation>Verworfen: %1.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="35"/>
        <source>%1 × %2 × %3</source>
        <translation>%1 × %2 × %3</translation>
    </message>
</context>
<context>
    <name>btview::HistogramWidget</name>
    <message>
        <location filename="../app/btview/HistogramWidget.cpp" line="16"/>
        <source>Drag a marker to move its isovalue</source>
        <translation>Ziehen Sie eine Markierung, um ihren Isowert zu verschieben</translation>
    </message>
    <message>
        <location filename="../app/btview/HistogramWidget.cpp" line="54"/>
        <source>No scan</source>
        <translation>Keine Aufnahme</translation>
    </message>
</context>
<context>
    <name>btview::MainWindow</name>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="523"/>
        <source>&amp;Renderer</source>
        <translation>&amp;Renderer</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="524"/>
        <source>&amp;Automatic (CPU on software OpenGL)</source>
        <translation>&amp;Automatisch (CPU bei Software-OpenGL)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="525"/>
        <source>&amp;GPU</source>
        <translation>&amp;GPU</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="526"/>
        <source>&amp;CPU Ray Caster</source>
        <translation>&amp;CPU-Raycaster</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="784"/>
        <source>CPU ray caster: %1 threads</source>
        <translation>CPU-Raycaster: %1 Threads</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="170"/>
        <source>Mesh export cancelled; nothing was written.</source>
        <translation>Netzexport abgebrochen; nichts wurde geschrieben.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="22"/>
        <source>%1  %2  %3 mm</source>
        <translation>%1  %2  %3 mm</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="38"/>
        <source>Cursor: %1</source>
        <translation>Cursor: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="47"/>
        <source>  voxel %1, %2, %3: %4</source>
        <translation>  Voxel %1, %2, %3: %4</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="64"/>
        <source>No surface under the pointer</source>
        <translation>Keine Fläche unter dem Zeiger</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="70"/>
        <source>Cursor at %1, on the surface at %2 (%3)</source>
        <translation>Cursor bei %1, auf der Fläche bei %2 (%3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="510"/>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="510"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="511"/>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="511"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="515"/>
        <location filename="../app/btview/MainWindowMessages.cpp" line="27"/>
        <source>BTView</source>
        <translation>BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="516"/>
        <source>%1 — BTView</source>
        <translation>%1 — BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="517"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="518"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="519"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="520"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="522"/>
        <source>&amp;Layout</source>
        <translation>An&amp;ordnung</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="527"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="528"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="529"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="530"/>
        <source>&amp;Open Scan File…</source>
        <translation>Aufnahme&amp;datei öffnen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="531"/>
        <source>Open &amp;DICOM Folder…</source>
        <translation>&amp;DICOM-Ordner öffnen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="532"/>
        <source>Open &amp;Sample Scan</source>
        <translation>&amp;Beispielaufnahme öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="533"/>
        <source>&amp;Save Screenshot…</source>
        <translation>Bildschirmfoto &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="534"/>
        <source>&amp;Copy View to Clipboard</source>
        <translation>Ansicht in die Zwischenablage &amp;kopieren</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="535"/>
        <source>Copy &amp;Layout to Clipboard</source>
        <translation>&amp;Layout in die Zwischenablage kopieren</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="536"/>
        <source>Open from &amp;PACS…</source>
        <translation>Aus &amp;PACS öffnen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="537"/>
        <source>Send View to PACS</source>
        <translation>Ansicht an PACS senden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="538"/>
        <source>Send Layout to PACS</source>
        <translation>Anordnung an PACS senden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="539"/>
        <source>&amp;Export Isosurface Mesh…</source>
        <translation>Isoflächen-Netz &amp;exportieren…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="540"/>
        <source>C&amp;rop and Pruning…</source>
        <translation>Zuschneiden und A&amp;usdünnen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="542"/>
        <source>Keep a box of the scan&apos;s samples, or leave more of the background off the GPU</source>
        <translation>Einen Quader der Messwerte behalten oder mehr Hintergrund von der GPU fernhalten</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="543"/>
        <source>C&amp;ancel Conversion</source>
        <translation>Umwandlung a&amp;bbrechen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="544"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Anterior</source>
        <translation>&amp;Anterior</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Posterior</source>
        <translation>&amp;Posterior</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Left</source>
        <translation>&amp;Links</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Right</source>
        <translation>&amp;Rechts</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Superior</source>
        <translation>&amp;Superior</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Inferior</source>
        <translation>&amp;Inferior</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="549"/>
        <source>Reset &amp;Camera</source>
        <translation>&amp;Kamera zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="550"/>
        <source>&amp;Perspective Projection</source>
        <translation>P&amp;erspektivische Projektion</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="551"/>
        <source>&amp;Gooch Lighting</source>
        <translation>&amp;Gooch-Beleuchtung</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="552"/>
        <source>P&amp;hong Lighting</source>
        <translation>P&amp;hong-Beleuchtung</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="555"/>
        <source>&amp;Single View</source>
        <translation>&amp;Einzelansicht</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="556"/>
        <source>&amp;1 × 2 Views</source>
        <translation>&amp;1 × 2 Ansichten</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="557"/>
        <source>&amp;2 × 2 Views</source>
        <translation>&amp;2 × 2 Ansichten</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="558"/>
        <source>&amp;MPR + 3D (Axial, Sagittal, Coronal)</source>
        <translation>&amp;MPR + 3D (axial, sagittal, koronal)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="560"/>
        <source>A&amp;xial Slice + 3D</source>
        <translation>A&amp;xiale Schicht + 3D</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="561"/>
        <source>Axial Samples and &amp;Reconstruction + 3D</source>
        <translation>Axiale Messwerte und &amp;Rekonstruktion + 3D</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="563"/>
        <source>&amp;Window/Level</source>
        <translation>&amp;Fenster/Lage</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="565"/>
        <source>Lin&amp;k Cameras</source>
        <translation>Kameras &amp;verknüpfen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="566"/>
        <source>&amp;Orientation of Scans Without One…</source>
        <translation>&amp;Orientierung von Aufnahmen ohne Angabe…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="567"/>
        <source>&amp;Clipping…</source>
        <translation>&amp;Zuschnitt…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="568"/>
        <source>Slice Shows the BT &amp;Reconstruction</source>
        <translation>Schicht zeigt die BT-&amp;Rekonstruktion</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="570"/>
        <source>The slice view last clicked shows the BT reconstruction of the first 3D view&apos;s filter instead of the scan&apos;s samples (R in a slice view)</source>
        <translation>Die zuletzt angeklickte Schichtansicht zeigt die BT-Rekonstruktion mit dem Filter der ersten 3D-Ansicht statt der Messwerte des Scans (R in einer Schichtansicht)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="572"/>
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="573"/>
        <source>&amp;Cursor Only</source>
        <translation>Nur &amp;Cursor</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="574"/>
        <source>&amp;Distance (two picks)</source>
        <translation>&amp;Abstand (zwei Punkte)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="575"/>
        <source>&amp;Angle (three picks, at the second)</source>
        <translation>&amp;Winkel (drei Punkte, am zweiten)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="576"/>
        <source>Measurements</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="577"/>
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="578"/>
        <source>Save Sessio&amp;n…</source>
        <translation>Sitzung &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="579"/>
        <source>Open Sess&amp;ion…</source>
        <translation>Sitzung ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="580"/>
        <source>Crop box and clip plane: the surfaces end exactly at them</source>
        <translation>Zuschnittquader und Schnittebene: die Flächen enden genau an ihnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="581"/>
        <source>Flip or permute the axes of a scan whose file gives no orientation (its letters are marked with ?)</source>
        <translation>Die Achsen einer Aufnahme ohne Orientierungsangabe spiegeln oder vertauschen (ihre Buchstaben tragen ein ?)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="583"/>
        <source>&amp;About BTView</source>
        <translation>Ü&amp;ber BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="584"/>
        <source>BTView &amp;User Guide</source>
        <translation>BTView-&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="585"/>
        <source>Controls</source>
        <translation>Steuerung</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="586"/>
        <source>Main toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="588"/>
        <source>Open a scan file (%1)</source>
        <translation>Eine Aufnahmedatei öffnen (%1)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="589"/>
        <source>Open the built-in sample head CT</source>
        <translation>Das eingebaute Beispiel-Kopf-CT öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="590"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="591"/>
        <location filename="../app/btview/MainWindowActions.cpp" line="340"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="593"/>
        <source>Open a scan (Ctrl+O), a DICOM folder (Ctrl+Shift+O), drop a file here, or open the sample scan (Ctrl+Alt+O).</source>
        <translation>Öffnen Sie eine Aufnahme (Strg+O) oder einen DICOM-Ordner (Strg+Umschalt+O), ziehen Sie eine Datei hierher oder öffnen Sie die Beispielaufnahme (Strg+Alt+O).</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="619"/>
        <source>No translation for &apos;%1&apos;; using English.</source>
        <translation>Keine Übersetzung für „%1“; Englisch wird verwendet.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowMessages.cpp" line="25"/>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/MainWindowMessages.cpp" line="48"/>
        <source>%n import warnings (hover for all)</source>
        <translation>
            <numerusform>%n Importwarnung (alle im Tooltip)</numerusform>
            <numerusform>%n Importwarnungen (alle im Tooltip)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowMessages.cpp" line="62"/>
        <source>OpenGL is software rendering here (%1): exact frames take seconds, drags show a preview. A GPU driver makes the views interactive.</source>
        <translation>OpenGL rendert hier in Software (%1): exakte Bilder dauern Sekunden, beim Ziehen erscheint eine Vorschau. Ein GPU-Treiber macht die Ansichten interaktiv.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="756"/>
        <source>The user guide is missing from this build.</source>
        <translation>Das Benutzerhandbuch fehlt in dieser Version.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="762"/>
        <source>BTView User Guide</source>
        <translation>BTView-Benutzerhandbuch</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="785"/>
        <source>GPU: %1 MiB</source>
        <translation>GPU: %1 MiB</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="790"/>
        <source>Memory: %1 MiB</source>
        <translation>Speicher: %1 MiB</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="795"/>
        <source>Triangles: %1</source>
        <translation>Dreiecke: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="796"/>
        <source>Tetrahedra: %1</source>
        <translation>Tetraeder: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="797"/>
        <source>Frame: %1 ms</source>
        <translation>Bild: %1 ms</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="75"/>
        <source>%1: no such file or folder</source>
        <translation>%1: Datei oder Ordner nicht gefunden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="84"/>
        <source>Looking for DICOM series in %1</source>
        <translation>Suche DICOM-Serien in %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="89"/>
        <source>Looking for DICOM series in %1…</source>
        <translation>Suche DICOM-Serien in %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="119"/>
        <source>DICOM search in %1 cancelled</source>
        <translation>DICOM-Suche in %1 abgebrochen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="128"/>
        <source>Skipped %1</source>
        <translation>Übersprungen: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="321"/>
        <source>Marching cubes (VTK flying edges)</source>
        <translation>Marching Cubes (VTK Flying Edges)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="323"/>
        <source>(converting; showing the previous filter)</source>
        <translation>(wird umgewandelt; der vorige Filter wird gezeigt)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="340"/>
        <source>Rendering the screenshot…</source>
        <translation>Bildschirmfoto wird dargestellt…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="411"/>
        <source>Saved %1 (%2 × %3)</source>
        <translation>%1 gespeichert (%2 × %3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="414"/>
        <source>screenshot: cannot write %1</source>
        <translation>Bildschirmfoto: %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="421"/>
        <source>Screenshot cancelled; nothing was written.</source>
        <translation>Bildschirmfoto abgebrochen; nichts wurde geschrieben.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="429"/>
        <location filename="../app/btview/MainWindowSession.cpp" line="123"/>
        <source>Nothing to save yet: open a scan first.</source>
        <translation>Noch nichts zu speichern: öffnen Sie zuerst eine Aufnahme.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="437"/>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="441"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="488"/>
        <source>Copy cancelled.</source>
        <translation>Kopieren abgebrochen.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="493"/>
        <source>Copied the view to the clipboard.</source>
        <translation>Die Ansicht wurde in die Zwischenablage kopiert.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="493"/>
        <source>Copied the layout to the clipboard.</source>
        <translation>Layout in die Zwischenablage kopiert.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="21"/>
        <source>There is no scan to crop: a .btv file holds a converted volume, not its samples. Open the scan itself.</source>
        <translation>Es gibt keinen Scan zum Zuschneiden: Eine .btv-Datei enthält ein konvertiertes Volumen, nicht seine Messwerte. Öffnen Sie den Scan selbst.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="31"/>
        <source>%1 (cropped to %2 × %3 × %4)</source>
        <translation>%1 (zugeschnitten auf %2 × %3 × %4)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="36"/>
        <source>Cropping %1 to the samples %2</source>
        <translation>%1 wird auf die Messwerte %2 zugeschnitten</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="40"/>
        <source>Returning to the whole of %1</source>
        <translation>Zurück zum ganzen %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="65"/>
        <source>It is converted on demand: only the bricks its isosurfaces can meet.</source>
        <translation>Er wird bei Bedarf konvertiert: nur die Bricks, die seine Isoflächen treffen können.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="68"/>
        <source>This scan&apos;s whole conversion needs %1 of weights; this GPU holds %2.</source>
        <translation>Die ganze Konvertierung dieses Scans braucht %1 Gewichte; diese GPU fasst %2.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="71"/>
        <source>This scan&apos;s whole conversion needs %1 of memory; %2 is free for it.</source>
        <translation>Die ganze Konvertierung dieses Scans braucht %1 Speicher; %2 sind dafür frei.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="74"/>
        <source>This scan&apos;s whole conversion has %1 of weights, more than the CPU ray caster converts whole (%2).</source>
        <translation>Die ganze Konvertierung dieses Scans hat %1 Gewichte, mehr als der CPU-Raycaster ganz konvertiert (%2).</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="77"/>
        <source>on demand</source>
        <translation>bei Bedarf</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="90"/>
        <source>Pruning off: every brick is uploaded</source>
        <translation>Ausdünnen aus: jeder Block wird hochgeladen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="92"/>
        <source>Pruning the bricks within %1 of the background</source>
        <translation>Blöcke innerhalb von %1 um den Hintergrund werden ausgelassen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="95"/>
        <source>Pruning with the automatic epsilon (1 % of the weight range)</source>
        <translation>Ausdünnen mit automatischem Epsilon (1 % des Gewichtsbereichs)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="125"/>
        <source>Orientation of Scans Without One</source>
        <translation>Orientierung von Aufnahmen ohne Angabe</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="126"/>
        <source>Where the axes x, y and z of a scan whose file gives no orientation run, as patient directions (L/R, P/A, S/I; LPI: x to the left, y to the back, z downwards):</source>
        <translation>Wohin die Achsen x, y und z einer Aufnahme ohne Orientierungsangabe laufen, als Patientenrichtungen (L/R, P/A, S/I; LPI: x nach links, y nach hinten, z nach unten):</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="141"/>
        <source>Scans whose files give no orientation are taken as %1</source>
        <translation>Aufnahmen ohne Orientierungsangabe werden als %1 gelesen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="164"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="164"/>
        <source>Abdomen</source>
        <translation>Abdomen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="165"/>
        <source>Brain</source>
        <translation>Gehirn</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="165"/>
        <source>Bone</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="166"/>
        <source>Lung</source>
        <translation>Lunge</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="166"/>
        <source>From the histogram</source>
        <translation>Aus dem Histogramm</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="170"/>
        <source>%1 (%2/%3)</source>
        <translation>%1 (%2/%3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="215"/>
        <source>Open a scan first: the clipping is set within its box.</source>
        <translation>Öffnen Sie zuerst eine Aufnahme: der Zuschnitt liegt in ihrem Quader.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="500"/>
        <source>Nothing to export: open a scan and show an isosurface first.</source>
        <translation>Nichts zu exportieren: öffnen Sie eine Aufnahme und zeigen Sie eine Isofläche.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="519"/>
        <location filename="../app/btview/MainWindowActions.cpp" line="526"/>
        <source>Export isosurface mesh</source>
        <translation>Isoflächen-Netz exportieren</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="529"/>
        <source>Meshes (*.stl *.ply *.obj);;STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</source>
        <translation>Netze (*.stl *.ply *.obj);;STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="516"/>
        <source>Isosurface %1 at %2</source>
        <translation>Isofläche %1 bei %2</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="33"/>
        <source>%1, about %2 s left</source>
        <translation>%1, noch etwa %2 s</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="70"/>
        <source>Angle %1</source>
        <translation>Winkel %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="71"/>
        <source>Distance %1</source>
        <translation>Abstand %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="519"/>
        <source>Isosurface to export:</source>
        <translation>Zu exportierende Isofläche:</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="534"/>
        <source>Exporting the isosurface at %1 to %2…</source>
        <translation>Exportiere die Isofläche bei %1 nach %2…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="537"/>
        <source>Exporting the isosurface at %1…</source>
        <translation>Isofläche bei %1 wird exportiert…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="551"/>
        <source>Wrote %1 triangles to %2</source>
        <translation>%1 Dreiecke nach %2 geschrieben</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="558"/>
        <source>Open scan</source>
        <translation>Aufnahme öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="559"/>
        <source>Scans (*.nrrd *.nhdr *.mhd *.mha *.nii *.nii.gz *.slc *.btv *.dcm *.raw *.img *.dat);;All files (*)</source>
        <translation>Aufnahmen (*.nrrd *.nhdr *.mhd *.mha *.nii *.nii.gz *.slc *.btv *.dcm *.raw *.img *.dat);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="566"/>
        <source>Open DICOM folder</source>
        <translation>DICOM-Ordner öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="45"/>
        <source>There is no scan to save a session of.</source>
        <translation>Es gibt keine Aufnahme, deren Sitzung gespeichert werden könnte.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="51"/>
        <source>session: cannot write %1</source>
        <translation>Sitzung: %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="54"/>
        <source>Saved the session to %1</source>
        <translation>Sitzung in %1 gespeichert</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="61"/>
        <source>session %1: cannot read it</source>
        <translation>Sitzung %1: nicht lesbar</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="74"/>
        <source>session %1: its scan %2 is missing; the views are unchanged</source>
        <translation>Sitzung %1: ihre Aufnahme %2 fehlt; die Ansichten bleiben unverändert</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="80"/>
        <source>Opening the session %1</source>
        <translation>Öffne die Sitzung %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="97"/>
        <source>Warning: the series opened for the session is not the one it was saved with (%1)</source>
        <translation>Warnung: die für die Sitzung geöffnete Serie ist nicht die gespeicherte (%1)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="117"/>
        <source>Restored the session %1</source>
        <translation>Sitzung %1 wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="127"/>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="129"/>
        <location filename="../app/btview/MainWindowSession.cpp" line="139"/>
        <source>BTView sessions (*.json)</source>
        <translation>BTView-Sitzungen (*.json)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="138"/>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="16"/>
        <source>Opening the series retrieved into %1</source>
        <translation>Öffne die nach %1 abgerufene Serie</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="21"/>
        <source>PACS: %1</source>
        <translation>PACS: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="35"/>
        <source>Nothing to send yet: open a scan first.</source>
        <translation>Noch nichts zu senden: zuerst eine Aufnahme öffnen.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="39"/>
        <source>A picture is still being sent to the PACS.</source>
        <translation>Es wird noch ein Bild an das PACS gesendet.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="43"/>
        <source>Send to PACS cancelled.</source>
        <translation>Senden an PACS abgebrochen.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="56"/>
        <source>Cannot make the folder %1 for the sent pictures</source>
        <translation>Der Ordner %1 für die gesendeten Bilder lässt sich nicht anlegen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="69"/>
        <source>Sending %1 to %2…</source>
        <translation>Sende %1 an %2…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="74"/>
        <source>%1 (the picture is kept in %2)</source>
        <translation>%1 (das Bild bleibt in %2)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="78"/>
        <source>Sent %1 to %2.</source>
        <translation>%1 an %2 gesendet.</translation>
    </message>
</context>
<context>
    <name>btview::PacsDialog</name>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="42"/>
        <source>Open from PACS</source>
        <translation>Aus PACS öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="43"/>
        <source>DICOM node</source>
        <translation>DICOM-Knoten</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="61"/>
        <source>off (C-GET)</source>
        <translation>aus (C-GET)</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="62"/>
        <source>Retrieve by C-MOVE to our own storage SCP on this port; the server must know our AE title with this computer&apos;s address and the port</source>
        <translation>Per C-MOVE an den eigenen Speicherdienst (SCP) an diesem Port abrufen; der Server muss unseren AE-Titel mit der Adresse dieses Rechners und dem Port kennen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="64"/>
        <source>Test Connection</source>
        <translation>Verbindung testen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="68"/>
        <source>Add Node</source>
        <translation>Knoten hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="70"/>
        <source>Remove Node</source>
        <translation>Knoten entfernen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="76"/>
        <source>Node:</source>
        <translation>Knoten:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="82"/>
        <source>AE title:</source>
        <translation>AE-Titel:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="83"/>
        <source>Host:</source>
        <translation>Rechner:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="84"/>
        <source>Port:</source>
        <translation>Port:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="85"/>
        <source>Our AE title:</source>
        <translation>Eigener AE-Titel:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="86"/>
        <source>C-MOVE to our port:</source>
        <translation>C-MOVE an eigenen Port:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="89"/>
        <location filename="../app/btview/PacsDialog.cpp" line="106"/>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="93"/>
        <source>DOE^JANE, or with * and ?</source>
        <translation>MUSTER^ERIKA, oder mit * und ?</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="98"/>
        <source>YYYYMMDD-YYYYMMDD (either may be left out)</source>
        <translation>JJJJMMTT-JJJJMMTT (eine Seite darf fehlen)</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="109"/>
        <source>Patient name:</source>
        <translation>Patientenname:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="110"/>
        <source>Patient ID:</source>
        <translation>Patienten-ID:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="111"/>
        <source>Study dates:</source>
        <translation>Studiendaten:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="112"/>
        <source>Modality:</source>
        <translation>Modalität:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="113"/>
        <source>Accession number:</source>
        <translation>Auftragsnummer:</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Patient / series</source>
        <translation>Patient / Serie</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>ID / modality</source>
        <translation>ID / Modalität</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="123"/>
        <source>Retrieve and Open</source>
        <translation>Abrufen und öffnen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="126"/>
        <source>Cancel Retrieve</source>
        <translation>Abruf abbrechen</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="242"/>
        <source>Testing the connection to %1…</source>
        <translation>Teste die Verbindung zu %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="244"/>
        <source>%1 answers.</source>
        <translation>%1 antwortet.</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="261"/>
        <source>Study dates: write YYYYMMDD-YYYYMMDD, not &apos;%1&apos;.</source>
        <translation>Studiendaten: JJJJMMTT-JJJJMMTT schreiben, nicht „%1“.</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="268"/>
        <source>Searching %1…</source>
        <translation>Durchsuche %1…</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/PacsDialog.cpp" line="276"/>
        <source>%n studies</source>
        <translation>
            <numerusform>%n Studie</numerusform>
            <numerusform>%n Studien</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/PacsDialog.cpp" line="277"/>
        <source>%n series</source>
        <translation>
            <numerusform>%n Serie</numerusform>
            <numerusform>%n Serien</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="295"/>
        <source>Retrieving series %1 from %2…</source>
        <translation>Rufe Serie %1 von %2 ab…</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="301"/>
        <source>Series %1 is in the cache.</source>
        <translation>Serie %1 liegt im Zwischenspeicher.</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="315"/>
        <source>Series %1: %2 images (%3 received).</source>
        <translation>Serie %1: %2 Bilder (%3 empfangen).</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="338"/>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="357"/>
        <source>Series %1</source>
        <translation>Serie %1</translation>
    </message>
</context>
<context>
    <name>btview::RawDialog</name>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="23"/>
        <source>Read raw volume</source>
        <translation>Rohvolumen lesen</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="27"/>
        <source>%1 (%2 bytes)</source>
        <translation>%1 (%2 Byte)</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="43"/>
        <source>Dimensions (x, y, z):</source>
        <translation>Abmessungen (x, y, z):</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="49"/>
        <source>Sample type:</source>
        <translation>Datentyp:</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="51"/>
        <source>Little endian</source>
        <translation>Little Endian</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="51"/>
        <source>Big endian</source>
        <translation>Big Endian</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="52"/>
        <source>Byte order:</source>
        <translation>Bytereihenfolge:</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="53"/>
        <source>Spacing (mm):</source>
        <translation>Abstand (mm):</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="56"/>
        <source>Header bytes to skip:</source>
        <translation>Zu überspringende Kopfbytes:</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="87"/>
        <source>The size matches the file.</source>
        <translation>Die Größe passt zur Datei.</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="88"/>
        <source>This needs %1 bytes, the file has %2.</source>
        <translation>Dafür sind %1 Byte nötig, die Datei hat %2.</translation>
    </message>
</context>
<context>
    <name>btview::RegionDialog</name>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="21"/>
        <source>Crop and Pruning</source>
        <translation>Zuschneiden und Ausdünnen</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="24"/>
        <source>Crop: the samples to keep</source>
        <translation>Zuschnitt: die zu behaltenden Messwerte</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="26"/>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="27"/>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>x (columns)</source>
        <translation>x (Spalten)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>y (rows)</source>
        <translation>y (Zeilen)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>z (slices)</source>
        <translation>z (Schichten)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="54"/>
        <source>Whole Scan</source>
        <translation>Ganzer Scan</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="64"/>
        <source>Near-background pruning</source>
        <translation>Ausdünnen nahe dem Hintergrund</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="66"/>
        <source>Leave out bricks whose weights all lie within epsilon of the background</source>
        <translation>Blöcke auslassen, deren Gewichte alle innerhalb von Epsilon um den Hintergrund liegen</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="70"/>
        <source>Automatic epsilon (1 % of the weight range)</source>
        <translation>Automatisches Epsilon (1 % des Gewichtsbereichs)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="86"/>
        <source>Epsilon (scan units)</source>
        <translation>Epsilon (Einheiten des Scans)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="87"/>
        <source>A larger epsilon, or a crop, leaves more of the volume off the GPU. Isosurfaces within the pruned band are drawn from an unpruned upload.</source>
        <translation>Ein größeres Epsilon oder ein Zuschnitt hält mehr vom Volumen von der GPU fern. Isoflächen im ausgelassenen Band werden aus einem vollständigen Upload gezeichnet.</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="107"/>
        <source>%1 samples, %2 mm</source>
        <translation>%1 Messwerte, %2 mm</translation>
    </message>
</context>
<context>
    <name>btview::RenderWorker</name>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="52"/>
        <source>OpenGL: there is no context to share with the views (the application must set Qt::AA_ShareOpenGLContexts before it starts)</source>
        <translation>OpenGL: Es gibt keinen Kontext, den die Ansichten teilen können (die Anwendung muss Qt::AA_ShareOpenGLContexts vor dem Start setzen)</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="58"/>
        <source>OpenGL: could not create a context shared with the views</source>
        <translation>OpenGL: Ein mit den Ansichten geteilter Kontext konnte nicht erzeugt werden</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="63"/>
        <source>OpenGL: BTView needs OpenGL 4.3 core; this driver gives %1</source>
        <translation>OpenGL: BTView braucht OpenGL 4.3 Core; dieser Treiber bietet %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="387"/>
        <source>No volume is shown.</source>
        <translation>Es wird kein Volumen gezeigt.</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="501"/>
        <source>The GPU cannot take this view&apos;s volume, so the CPU ray caster draws it (the same image): %1</source>
        <translation>Die GPU kann das Volumen dieser Ansicht nicht aufnehmen, daher zeichnet es der CPU-Raycaster (dasselbe Bild): %1</translation>
    </message>
</context>
<context>
    <name>btview::ScreenshotDialog</name>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="14"/>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="18"/>
        <source>The active view</source>
        <translation>Die aktive Ansicht</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="18"/>
        <source>The whole layout</source>
        <translation>Die ganze Anordnung</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="19"/>
        <source>Show:</source>
        <translation>Zeigen:</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="22"/>
        <source>Window size</source>
        <translation>Fenstergröße</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="22"/>
        <source>Chosen size</source>
        <translation>Gewählte Größe</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="23"/>
        <source>Size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="35"/>
        <source>Width × height:</source>
        <translation>Breite × Höhe:</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="36"/>
        <source>Transparent background</source>
        <translation>Transparenter Hintergrund</translation>
    </message>
</context>
<context>
    <name>btview::SeriesDialog</name>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="50"/>
        <source>Choose a series</source>
        <translation>Serie wählen</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/SeriesDialog.cpp" line="53"/>
        <source>%1 holds %n series.</source>
        <translation>
            <numerusform>%1 enthält %n Serie.</numerusform>
            <numerusform>%1 enthält %n Serien.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Modality</source>
        <translation>Modalität</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Date and time</source>
        <translation>Datum und Uhrzeit</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Position</source>
        <translation>Lage</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Spacing (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Slices</source>
        <translation>Schichten</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Notes</source>
        <translation>Hinweise</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Patient ID</source>
        <translation>Patienten-ID</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="74"/>
        <source>%1 (volume %2 of %3: %4)</source>
        <translation>%1 (Volumen %2 von %3: %4)</translation>
    </message>
</context>
<context>
    <name>btview::SliceRender</name>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="239"/>
        <source>Axial</source>
        <translation>Axial</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="240"/>
        <source>Coronal</source>
        <translation>Koronal</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="241"/>
        <source>Sagittal</source>
        <translation>Sagittal</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="253"/>
        <source>BT reconstruction (dimmed: samples, not converted)</source>
        <translation>BT-Rekonstruktion (abgedunkelt: Messwerte, nicht konvertiert)</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="257"/>
        <source>BT reconstruction</source>
        <translation>BT-Rekonstruktion</translation>
    </message>
</context>
<context>
    <name>btview::SurfacePresets</name>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="11"/>
        <source>Skin</source>
        <translation>Haut</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="13"/>
        <source>Bone</source>
        <translation>Knochen</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="15"/>
        <source>Skin over bone</source>
        <translation>Haut über Knochen</translation>
    </message>
</context>
<context>
    <name>btview::ViewWidget</name>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="268"/>
        <source>Refining: %1 % drawn</source>
        <translation>Verfeinerung: %1 % gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="272"/>
        <source>Preview (flying edges); its bricks are not converted</source>
        <translation>Vorschau (Flying Edges); seine Bricks sind nicht umgerechnet</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="274"/>
        <source>Preview (flying edges); the exact image follows</source>
        <translation>Vorschau (Flying Edges); das exakte Bild folgt</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="275"/>
        <source>Preview (flying edges); exact image when you let go</source>
        <translation>Vorschau (Flying Edges); exaktes Bild nach dem Loslassen</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="277"/>
        <source>Updating…</source>
        <translation>Wird aktualisiert…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="286"/>
        <source>Converting %1 (%2)…</source>
        <translation>%1 wird umgewandelt (%2)…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="289"/>
        <source>This view cannot draw: %1</source>
        <translation>Diese Ansicht kann nicht zeichnen: %1</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="295"/>
        <source>Rendering…</source>
        <translation>Wird dargestellt…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="296"/>
        <source>Rendering %1…</source>
        <translation>%1 wird dargestellt…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="426"/>
        <source>screenshot: no volume is shown</source>
        <translation>Bildschirmfoto: kein Volumen wird angezeigt</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="429"/>
        <source>screenshot: %1x%2 is outside 1..16384</source>
        <translation>Bildschirmfoto: %1×%2 liegt außerhalb von 1..16384</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="433"/>
        <source>screenshot: the renderer has stopped</source>
        <translation>Bildschirmfoto: der Renderer wurde beendet</translation>
    </message>
</context>
<context>
    <name>btview::WorkstationModel</name>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="82"/>
        <source>filter %1</source>
        <translation>Filter %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="84"/>
        <source>isovalue</source>
        <translation>Isowert</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="86"/>
        <source>isosurfaces</source>
        <translation>Isoflächen</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="87"/>
        <source>view settings</source>
        <translation>Ansichtseinstellungen</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="100"/>
        <source>window %1/%2</source>
        <translation>Fenster %1/%2</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="184"/>
        <source>Opening %1</source>
        <translation>Öffne %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="232"/>
        <source>Loaded %1: %2 × %3 × %4 samples, values %5 … %6</source>
        <translation>%1 geladen: %2 × %3 × %4 Abtastwerte, Werte %5 … %6</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="253"/>
        <location filename="../app/workstation/WorkstationModel.cpp" line="355"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="268"/>
        <source>Showing the preview of %1 while its bricks are converted</source>
        <translation>Vorschau von %1, während seine Bricks umgerechnet werden</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="270"/>
        <source>Showing the preview of %1, and its exact surfaces as its bricks are converted</source>
        <translation>Zeige die Vorschau von %1 und seine exakten Flächen, während seine Bricks umgerechnet werden</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="358"/>
        <source>Cancelled; %1 shows its preview, without the exact image (any change of an isovalue or the filter converts it)</source>
        <translation>Abgebrochen; %1 zeigt seine Vorschau ohne das exakte Bild (jede Änderung eines Isowerts oder des Filters rechnet es um)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="362"/>
        <source>Cancelled; the views are unchanged.</source>
        <translation>Abgebrochen; die Ansichten sind unverändert.</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="390"/>
        <source>Converted with %1 on demand: %2 of %3 bricks, %4 MiB of weights (%5)</source>
        <translation>Mit %1 bei Bedarf umgewandelt: %2 von %3 Blöcken, %4 MiB Gewichte (%5)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="397"/>
        <source>Dropped %1 bricks, the least recently used, to stay within the memory budget</source>
        <translation>%1 Bricks verworfen, die am längsten nicht gebrauchten, um im Speicherbudget zu bleiben</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="400"/>
        <source>Converted with %1: %2 MiB of weights (%3)</source>
        <translation>Umgewandelt mit %1: %2 MiB Gewichte (%3)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="455"/>
        <source>Converting the bricks for the isovalues %1</source>
        <translation>Die Blöcke für die Isowerte %1 werden umgewandelt</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="462"/>
        <source>%1 holds a volume that is already converted; open the original scan to use another filter.</source>
        <translation>%1 enthält ein bereits umgewandeltes Volumen; öffnen Sie die ursprüngliche Aufnahme, um einen anderen Filter zu verwenden.</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="538"/>
        <source>clipping</source>
        <translation>Zuschnitt</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="652"/>
        <source>angle %1</source>
        <translation>Winkel %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="653"/>
        <source>distance %1</source>
        <translation>Abstand %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="663"/>
        <source>remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
</context>
</TS>
