<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>btv</name>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="534"/>
        <source>marching cubes: the reference needs the original scan, not a converted .btv file</source>
        <translation>marching cubes : la référence demande l’examen d’origine, pas un fichier .btv converti</translation>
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
Qt %2 (compilé avec %3)
VTK %4
DCMTK %5
OpenGL : %6</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="14"/>
        <source>not initialised yet</source>
        <translation>pas encore initialisé</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="18"/>
        <source>About BTView</source>
        <translation>À propos de BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/AboutDialog.cpp" line="21"/>
        <source>&lt;h3&gt;BTView&lt;/h3&gt;&lt;p&gt;Exact isosurfaces of CT and MR scans through Bézier-tetrahedron volumes.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;BTView&lt;/h3&gt;&lt;p&gt;Isosurfaces exactes d’examens CT et IRM grâce aux volumes de tétraèdres de Bézier.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>btview::ClipDialog</name>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="23"/>
        <source>Clipping</source>
        <translation>Découpe</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="26"/>
        <source>Crop box (patient LPS, mm)</source>
        <translation>Boîte de découpe (patient LPS, mm)</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="28"/>
        <source>Keep only the box</source>
        <translation>Ne garder que la boîte</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>x (R → L):</source>
        <translation>x (R → L) :</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>y (A → P):</source>
        <translation>y (A → P) :</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="31"/>
        <source>z (I → S):</source>
        <translation>z (I → S) :</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="51"/>
        <source>Clip plane</source>
        <translation>Plan de coupe</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="53"/>
        <source>Cut away the side towards the viewer</source>
        <translation>Retirer le côté tourné vers l’observateur</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="55"/>
        <source>&amp;Facing the View</source>
        <translation>&amp;Face à la vue</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="63"/>
        <source>Along its normal:</source>
        <translation>Le long de sa normale :</translation>
    </message>
    <message>
        <location filename="../app/btview/ClipDialog.cpp" line="84"/>
        <source>Fill the cuts with the scan&apos;s values (the slices&apos; window)</source>
        <translation>Remplir les coupes avec les valeurs du scan (fenêtre des coupes)</translation>
    </message>
</context>
<context>
    <name>btview::CommandLine</name>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="132"/>
        <source>Who draws the exact isosurfaces: gl (the GPU, the default), cpu (the CPU ray caster) or auto (the CPU on software OpenGL).</source>
        <translation>Qui dessine les isosurfaces exactes : gl (le GPU, par défaut), cpu (le lancer de rayons sur CPU) ou auto (le CPU en OpenGL logiciel).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="251"/>
        <source>--backend takes gl, cpu or auto, not &apos;%1&apos;</source>
        <translation>--backend attend gl, cpu ou auto, pas &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="273"/>
        <source>--iso takes VALUE[:COLOR[:OPACITY]], not &apos;%1&apos;</source>
        <translation>--iso attend VALEUR[:COULEUR[:OPACITÉ]], pas « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="286"/>
        <source>--size takes WxH (1..16384), not &apos;%1&apos;</source>
        <translation>--size attend LxH (1..16384), pas « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="292"/>
        <source>--view takes anterior, posterior, left, right, superior or inferior</source>
        <translation>--view attend anterior, posterior, left, right, superior ou inferior</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="309"/>
        <source>--zoom takes a factor between 0.05 and 50, not &apos;%1&apos;</source>
        <translation>--zoom attend un facteur entre 0,05 et 50, pas « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="232"/>
        <source>unknown option &apos;%1&apos;</source>
        <translation>option inconnue « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="57"/>
        <source>Open the bundled sample scan.</source>
        <translation>Ouvrir l’examen d’exemple fourni.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="59"/>
        <source>DICOM series (1-based index or UID).</source>
        <translation>Série DICOM (index à partir de 1 ou UID).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="63"/>
        <source>Filter (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7), optionally with partition and continuity.</source>
        <translation>Filtre (bspline, catmull-rom, gauss0.5, gauss0.6, gauss0.7), avec partition et continuité en option.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="67"/>
        <source>freudenthal, face-divided or face-centered.</source>
        <translation>freudenthal, face-divided ou face-centered.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="69"/>
        <source>c0, c1 or c1-soft.</source>
        <translation>c0, c1 ou c1-soft.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="72"/>
        <source>Up to 4 isosurfaces: --iso 500:skin:0.3 1150 (COLOR is skin, bone, a name or #rrggbb).</source>
        <translation>Jusqu’à 4 isosurfaces : --iso 500:skin:0.3 1150 (COULEUR : skin, bone, un nom ou #rrggbb).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="77"/>
        <source>Views side by side; mpr: the axial, sagittal and coronal slices beside the 3D view; slice: the axial slice beside the 3D view; compare: the axial slice&apos;s samples and its BT reconstruction beside the 3D view.</source>
        <translation>Vues côte à côte ; mpr : les coupes axiale, sagittale et coronale à côté de la vue 3D ; slice : la coupe axiale à côté de la vue 3D ; compare : les échantillons de la coupe axiale et sa reconstruction BT à côté de la vue 3D.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="83"/>
        <source>The cursor at the patient point X Y Z (LPS, mm): the slices go through it.</source>
        <translation>Le curseur au point patient X Y Z (LPS, mm) : les coupes passent par lui.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="87"/>
        <source>Restore a saved session (its scan, views, slices, window and cursor).</source>
        <translation>Restaurer une session enregistrée (examen, vues, coupes, fenêtre et curseur).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="91"/>
        <source>Keep the box X0 X1 Y0 Y1 Z0 Z1 (patient LPS, mm) of the volume: the surfaces end exactly at its faces.</source>
        <translation>Garder la boîte X0 X1 Y0 Y1 Z0 Z1 (patient LPS, mm) du volume : les surfaces s’arrêtent exactement à ses faces.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="96"/>
        <source>Keep the half-space NX x + NY y + NZ z &lt;= D (patient LPS, mm).</source>
        <translation>Garder le demi-espace NX x + NY y + NZ z &lt;= D (patient LPS, mm).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="100"/>
        <source>Fill the cuts of --clip-box and --clip-plane with the scan&apos;s values, under the slices&apos; window.</source>
        <translation>Remplir les coupes de --clip-box et --clip-plane avec les valeurs du scan, dans la fenêtre des coupes.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="104"/>
        <source>The slices&apos; window: WIDTH/LEVEL (400/40) or a preset (series, abdomen, brain, bone, lung; histogram for MR).</source>
        <translation>La fenêtre des coupes : LARGEUR/NIVEAU (400/40) ou un préréglage (series, abdomen, brain, bone, lung ; histogram pour l’IRM).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="109"/>
        <source>One filter per view of the layout; &quot;mc&quot; is the marching-cubes reference (VTK flying edges of the scan).</source>
        <translation>Un filtre par vue de la disposition ; « mc » est la référence marching cubes (flying edges de VTK sur l’examen).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="113"/>
        <source>anterior, posterior, left, right, superior or inferior.</source>
        <translation>anterior, posterior, left, right, superior ou inferior.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="117"/>
        <source>Turn the view about the image&apos;s up axis.</source>
        <translation>Tourner la vue autour de l’axe vertical de l’image.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="120"/>
        <source>Turn the view about the image&apos;s right axis.</source>
        <translation>Tourner la vue autour de l’axe horizontal de l’image.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="123"/>
        <source>Magnify the standard framing (0.05 to 50).</source>
        <translation>Agrandir le cadrage standard (0,05 à 50).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="127"/>
        <source>Perspective projection (default: orthographic).</source>
        <translation>Projection perspective (par défaut : orthographique).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="129"/>
        <source>Phong shading (default: Gooch cool-to-warm).</source>
        <translation>Ombrage de Phong (par défaut : Gooch froid-chaud).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="137"/>
        <source>Batch mode: render offscreen, write the PNG and exit (no window).</source>
        <translation>Mode batch : rendu hors écran, écrire le PNG et quitter (sans fenêtre).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="141"/>
        <source>Batch mode: also write the picture as a DICOM Secondary Capture of the scan&apos;s patient and study.</source>
        <translation>Mode lot : écrire aussi l’image en DICOM Secondary Capture avec le patient et l’étude de l’examen.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="146"/>
        <source>Batch mode: send the Secondary Capture (next to the PNG unless --secondary-capture names it) to a PACS by C-STORE.</source>
        <translation>Mode lot : envoyer le Secondary Capture (à côté du PNG, sauf si --secondary-capture le nomme) à un PACS par C-STORE.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="150"/>
        <source>Batch mode: image size (default 800x600, up to 16384x16384).</source>
        <translation>Mode batch : taille de l’image (800x600 par défaut, jusqu’à 16384x16384).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="154"/>
        <source>Batch mode: transparent background.</source>
        <translation>Mode batch : fond transparent.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="157"/>
        <source>For a scan whose file gives no orientation: the patient directions of its x, y and z axes, such as LPI (x left, y back, z down).</source>
        <translation>Pour un examen dont le fichier ne donne pas d’orientation : les directions patient de ses axes x, y et z, par exemple LPI (x vers la gauche, y vers l’arrière, z vers le bas).</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="162"/>
        <source>Batch mode: leave out the orientation letters and the captions.</source>
        <translation>Mode batch : omettre les lettres d’orientation et les légendes.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="165"/>
        <source>BTView: isosurfaces of CT and MR scans.</source>
        <translation>BTView : isosurfaces d’examens CT et IRM.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="171"/>
        <source>A scan: DICOM folder or file, NRRD, MHD, NIfTI, SLC or .btv.</source>
        <translation>Un examen : dossier ou fichier DICOM, NRRD, MHD, NIfTI, SLC ou .btv.</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="247"/>
        <source>--secondary-capture and --send go with --screenshot</source>
        <translation>--secondary-capture et --send vont avec --screenshot</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="256"/>
        <source>--orientation: %1</source>
        <translation>--orientation : %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="261"/>
        <source>only one scan can be given, not &apos;%1&apos; and &apos;%2&apos;</source>
        <translation>un seul examen peut être donné, pas « %1 » et « %2 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="266"/>
        <source>only one scan can be given, not --sample and &apos;%1&apos;</source>
        <translation>un seul examen possible, pas --sample et « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="277"/>
        <source>at most %1 isosurfaces</source>
        <translation>au plus %1 isosurfaces</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="302"/>
        <source>--%1 takes degrees, not &apos;%2&apos;</source>
        <translation>--%1 attend des degrés, pas « %2 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="315"/>
        <source>--layout takes 1, 1x2, 2x2, mpr, slice or compare, not &apos;%1&apos;</source>
        <translation>--layout prend 1, 1x2, 2x2, mpr, slice ou compare, pas « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="325"/>
        <source>--cursor takes X Y Z in mm, not &apos;%1&apos;</source>
        <translation>--cursor attend X Y Z en mm, pas « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="343"/>
        <source>--clip-box and --clip-plane take numbers (mm)</source>
        <translation>--clip-box et --clip-plane attendent des nombres (mm)</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="358"/>
        <source>unknown partition &apos;%1&apos;</source>
        <translation>partition inconnue « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="364"/>
        <source>unknown continuity &apos;%1&apos;</source>
        <translation>continuité inconnue « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="371"/>
        <source>unknown filter &apos;%1&apos;</source>
        <translation>filtre inconnu « %1 »</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="383"/>
        <source>unknown filter &apos;%1&apos; in --filters</source>
        <translation>filtre inconnu « %1 » dans --filters</translation>
    </message>
    <message>
        <location filename="../app/workstation/CommandLine.cpp" line="387"/>
        <source>--filters takes at most 4 filters</source>
        <translation>--filters accepte au plus 4 filtres</translation>
    </message>
</context>
<context>
    <name>btview::Compositor</name>
    <message>
        <location filename="../app/workstation/Compositor.cpp" line="93"/>
        <source>Marching cubes (VTK flying edges)</source>
        <translation>Marching cubes (flying edges de VTK)</translation>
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
        <translation>Filtre de reconstruction</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="173"/>
        <source>&amp;Filter:</source>
        <translation>&amp;Filtre :</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="175"/>
        <source>&amp;Partition:</source>
        <translation>&amp;Partition :</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="177"/>
        <source>&amp;Continuity:</source>
        <translation>&amp;Continuité :</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="179"/>
        <source>Isosurfaces</source>
        <translation>Isosurfaces</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="182"/>
        <source>Visible, value, colour, opacity</source>
        <translation>Visible, valeur, couleur, opacité</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="184"/>
        <source>Choose the colour</source>
        <translation>Choisir la couleur</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="185"/>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="186"/>
        <source>Isovalue</source>
        <translation>Isovaleur</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="188"/>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="189"/>
        <source>&amp;Lighting:</source>
        <translation>&amp;Éclairage :</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="191"/>
        <source>Gooch (cool to warm)</source>
        <translation>Gooch (du froid au chaud)</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="192"/>
        <source>Phong</source>
        <translation>Phong</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="193"/>
        <source>Perspective projection</source>
        <translation>Projection en perspective</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="194"/>
        <source>Marching-cubes reference (VTK flying edges of the scan)</source>
        <translation>Référence marching cubes (flying edges de VTK sur l’examen)</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="195"/>
        <source>Shows the isosurface of the trilinear scan, as conventional viewers extract it, for comparison with the BT volume</source>
        <translation>Montre l’isosurface de l’examen interpolé trilinéairement, telle que l’extraient les visionneuses classiques, pour la comparer au volume BT</translation>
    </message>
    <message>
        <location filename="../app/btview/ControlPanel.cpp" line="299"/>
        <source>Surface colour</source>
        <translation>Couleur de la surface</translation>
    </message>
</context>
<context>
    <name>btview::Converter</name>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="98"/>
        <source>Converting %1…</source>
        <translation>Conversion de %1…</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="99"/>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="157"/>
        <source>Reading %1</source>
        <translation>Lecture de %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="185"/>
        <source>Cropping</source>
        <translation>Recadrage</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="210"/>
        <source>Reading slice %1 of %2</source>
        <translation>Lecture de la coupe %1 sur %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="222"/>
        <source>Reading %1 (%2 %)</source>
        <translation>Lecture de %1 (%2 %)</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="293"/>
        <source>Planning the conversion</source>
        <translation>Planification de la conversion</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="200"/>
        <location filename="../app/workstation/Converter.cpp" line="248"/>
        <source>Measuring the value range</source>
        <translation>Mesure de la plage des valeurs</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="388"/>
        <source>Converting with %1 (%2 of %3)</source>
        <translation>Conversion avec %1 (%2 sur %3)</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="392"/>
        <source>Converting with %1</source>
        <translation>Conversion avec %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="420"/>
        <source>%1: %2 %</source>
        <translation>%1 : %2 %</translation>
    </message>
    <message>
        <location filename="../app/workstation/Converter.cpp" line="444"/>
        <source>Uploading to the GPU</source>
        <translation>Transfert vers le GPU</translation>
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
        <translation>faces divisées</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="55"/>
        <source>face-centred</source>
        <translation>centrée sur les faces</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="58"/>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="64"/>
        <source>Cubic B-spline</source>
        <translation>B-spline cubique</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="66"/>
        <source>Catmull-Rom</source>
        <translation>Catmull-Rom</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="68"/>
        <source>Gaussian σ 0.5</source>
        <translation>Gaussienne σ 0,5</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="70"/>
        <source>Gaussian σ 0.6</source>
        <translation>Gaussienne σ 0,6</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="72"/>
        <source>Gaussian σ 0.7</source>
        <translation>Gaussienne σ 0,7</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="80"/>
        <source>Freudenthal (6 per voxel)</source>
        <translation>Freudenthal (6 par voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="82"/>
        <source>Face-divided (12 per voxel)</source>
        <translation>Faces divisées (12 par voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="84"/>
        <source>Face-centred (24 per voxel)</source>
        <translation>Centrée sur les faces (24 par voxel)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="92"/>
        <source>C0</source>
        <translation>C0</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="94"/>
        <source>C1 (exact)</source>
        <translation>C1 (exacte)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="96"/>
        <source>C1 (soft)</source>
        <translation>C1 (souple)</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="104"/>
        <source>Smooth surfaces with little noise, but fine detail is slightly blurred.</source>
        <translation>Surfaces lisses et peu bruitées, mais les détails fins sont légèrement flous.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="106"/>
        <source>Interpolates the samples: sharpest detail, with slight ringing at edges.</source>
        <translation>Interpole les échantillons : détails les plus nets, avec un léger rebond aux bords.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="108"/>
        <source>The sharpest Gaussian; the hardest to fit, so its fit error is the largest.</source>
        <translation>La gaussienne la plus nette ; la plus difficile à ajuster, d’où la plus grande erreur d’ajustement.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="110"/>
        <source>A balance between sharpness and smoothing.</source>
        <translation>Un équilibre entre netteté et lissage.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="112"/>
        <source>The smoothest surfaces and the lowest fit error; small structures fade.</source>
        <translation>Les surfaces les plus lisses et la plus faible erreur d’ajustement ; les petites structures s’estompent.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="120"/>
        <source>Fewest tetrahedra: fastest and smallest, but the largest fit error.</source>
        <translation>Le moins de tétraèdres : le plus rapide et le plus compact, mais la plus grande erreur d’ajustement.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="122"/>
        <source>Twice the tetrahedra of Freudenthal, with a clearly smaller fit error.</source>
        <translation>Deux fois plus de tétraèdres que Freudenthal, avec une erreur d’ajustement nettement plus faible.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="124"/>
        <source>The most accurate fit, and the only one with exact C1; four times the memory.</source>
        <translation>L’ajustement le plus précis, le seul avec C1 exacte ; quatre fois plus de mémoire.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="132"/>
        <source>Continuous values; normals may crease slightly between tetrahedra.</source>
        <translation>Valeurs continues ; les normales peuvent former de légers plis entre les tétraèdres.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="134"/>
        <source>Smooth normals everywhere, exactly; needs the face-centred partition.</source>
        <translation>Normales exactement lisses partout ; nécessite la partition centrée sur les faces.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterChoice.cpp" line="136"/>
        <source>Nearly smooth normals on every partition, at a small cost in accuracy.</source>
        <translation>Normales presque lisses sur toutes les partitions, au prix d’une légère perte de précision.</translation>
    </message>
</context>
<context>
    <name>btview::FilterPlanner</name>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="52"/>
        <source>%1 on the GPU, which holds %2</source>
        <translation>%1 sur le GPU, qui contient %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="55"/>
        <source>%1 of memory, beyond its share of %2</source>
        <translation>%1 de mémoire, au-delà de sa part de %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="59"/>
        <source>%1 of weights, above the %2 the CPU ray caster converts whole</source>
        <translation>%1 de poids, au-delà des %2 que le lancer de rayons CPU convertit en entier</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="64"/>
        <source>%1 on demand</source>
        <translation>%1 à la demande</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="65"/>
        <source>%1 whole</source>
        <translation>%1 en entier</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="66"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="68"/>
        <source>and</source>
        <translation>et</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="76"/>
        <source>%1 MiB</source>
        <translation>%1 Mio</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="93"/>
        <source>the CPU ray caster</source>
        <translation>le lancer de rayons CPU</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="93"/>
        <source>the GPU</source>
        <translation>le GPU</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="96"/>
        <source>The scan (%1 samples) is too large even on demand for the isosurfaces at %2, drawn by %3: %4. Crop the scan, or use fewer isosurfaces.</source>
        <translation>Le scan (%1 échantillons) est trop grand, même à la demande, pour les isosurfaces à %2, dessinées par %3 : %4. Recadrez le scan ou utilisez moins d’isosurfaces.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="100"/>
        <source>The scan (%1 samples) is too large for the %2 partition, drawn by %3: %4. Choose a partition that fits; the view keeps what it shows.</source>
        <translation>Le scan (%1 échantillons) est trop grand pour la partition %2, dessinée par %3 : %4. Choisissez une partition qui convient ; la vue garde ce qu’elle montre.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="104"/>
        <source>The scan (%1 samples) is too large to convert whole with any partition, drawn by %2: %3. Crop the scan, or open a subset of its slices.</source>
        <translation>Le scan (%1 échantillons) est trop grand pour être converti en entier avec une partition quelconque, dessiné par %2 : %3. Recadrez le scan ou ouvrez une partie de ses coupes.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="116"/>
        <source>Converting %1 on demand for %2: %3 % of its bricks, those the isosurfaces at %4 can meet (about %5 of weights, %6 of memory). Another isovalue converts its bricks when you set it.</source>
        <translation>Conversion de %1 à la demande pour %2 : %3 % de ses briques, celles que les isosurfaces à %4 peuvent rencontrer (environ %5 de poids, %6 de mémoire). Une autre valeur d’isosurface convertit ses briques quand vous la choisissez.</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="122"/>
        <source>The scan (%1 samples) is too large for the %2 partition, drawn by %3. Using %4 instead (%5 of weights).</source>
        <translation>Le scan (%1 échantillons) est trop grand pour la partition %2, dessinée par %3. %4 est utilisée à la place (%5 de poids).</translation>
    </message>
    <message>
        <location filename="../app/workstation/FilterPlan.cpp" line="128"/>
        <source>Passed over: %1.</source>
        <translation>Écartées : %1.</translation>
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
        <translation>Faites glisser un repère pour déplacer son isovaleur</translation>
    </message>
    <message>
        <location filename="../app/btview/HistogramWidget.cpp" line="54"/>
        <source>No scan</source>
        <translation>Aucun examen</translation>
    </message>
</context>
<context>
    <name>btview::MainWindow</name>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="523"/>
        <source>&amp;Renderer</source>
        <translation>&amp;Rendu</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="524"/>
        <source>&amp;Automatic (CPU on software OpenGL)</source>
        <translation>&amp;Automatique (CPU en OpenGL logiciel)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="525"/>
        <source>&amp;GPU</source>
        <translation>&amp;GPU</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="526"/>
        <source>&amp;CPU Ray Caster</source>
        <translation>Lancer de rayons sur &amp;CPU</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="784"/>
        <source>CPU ray caster: %1 threads</source>
        <translation>Lancer de rayons sur CPU : %1 fils</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="170"/>
        <source>Mesh export cancelled; nothing was written.</source>
        <translation>Export du maillage annulé ; rien n’a été écrit.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="22"/>
        <source>%1  %2  %3 mm</source>
        <translation>%1  %2  %3 mm</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="38"/>
        <source>Cursor: %1</source>
        <translation>Curseur : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="47"/>
        <source>  voxel %1, %2, %3: %4</source>
        <translation>  voxel %1, %2, %3 : %4</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="64"/>
        <source>No surface under the pointer</source>
        <translation>Aucune surface sous le pointeur</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowCursor.cpp" line="70"/>
        <source>Cursor at %1, on the surface at %2 (%3)</source>
        <translation>Curseur à %1, sur la surface à %2 (%3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="510"/>
        <source>&amp;Undo %1</source>
        <translation>&amp;Annuler : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="510"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="511"/>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rétablir : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="511"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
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
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="518"/>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="519"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="520"/>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="522"/>
        <source>&amp;Layout</source>
        <translation>&amp;Disposition</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="527"/>
        <source>&amp;Settings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="528"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="529"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="530"/>
        <source>&amp;Open Scan File…</source>
        <translation>&amp;Ouvrir un fichier d’examen…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="531"/>
        <source>Open &amp;DICOM Folder…</source>
        <translation>Ouvrir un dossier &amp;DICOM…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="532"/>
        <source>Open &amp;Sample Scan</source>
        <translation>Ouvrir l’&amp;exemple</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="533"/>
        <source>&amp;Save Screenshot…</source>
        <translation>&amp;Enregistrer une capture…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="534"/>
        <source>&amp;Copy View to Clipboard</source>
        <translation>&amp;Copier la vue dans le presse-papiers</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="535"/>
        <source>Copy &amp;Layout to Clipboard</source>
        <translation>Copier la &amp;disposition dans le presse-papiers</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="536"/>
        <source>Open from &amp;PACS…</source>
        <translation>Ouvrir depuis le &amp;PACS…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="537"/>
        <source>Send View to PACS</source>
        <translation>Envoyer la vue au PACS</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="538"/>
        <source>Send Layout to PACS</source>
        <translation>Envoyer la disposition au PACS</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="539"/>
        <source>&amp;Export Isosurface Mesh…</source>
        <translation>E&amp;xporter le maillage de l’isosurface…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="540"/>
        <source>C&amp;rop and Pruning…</source>
        <translation>Recadrage et é&amp;lagage…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="542"/>
        <source>Keep a box of the scan&apos;s samples, or leave more of the background off the GPU</source>
        <translation>Garder une boîte des échantillons du scan, ou laisser plus de fond hors du GPU</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="543"/>
        <source>C&amp;ancel Conversion</source>
        <translation>&amp;Annuler la conversion</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="544"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Anterior</source>
        <translation>&amp;Antérieure</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Posterior</source>
        <translation>&amp;Postérieure</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="545"/>
        <source>&amp;Left</source>
        <translation>&amp;Gauche</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Right</source>
        <translation>&amp;Droite</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Superior</source>
        <translation>&amp;Supérieure</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="546"/>
        <source>&amp;Inferior</source>
        <translation>&amp;Inférieure</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="549"/>
        <source>Reset &amp;Camera</source>
        <translation>Réinitialiser la &amp;caméra</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="550"/>
        <source>&amp;Perspective Projection</source>
        <translation>Projection en p&amp;erspective</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="551"/>
        <source>&amp;Gooch Lighting</source>
        <translation>Éclairage &amp;Gooch</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="552"/>
        <source>P&amp;hong Lighting</source>
        <translation>Éclairage P&amp;hong</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="555"/>
        <source>&amp;Single View</source>
        <translation>Vue &amp;unique</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="556"/>
        <source>&amp;1 × 2 Views</source>
        <translation>&amp;1 × 2 vues</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="557"/>
        <source>&amp;2 × 2 Views</source>
        <translation>&amp;2 × 2 vues</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="558"/>
        <source>&amp;MPR + 3D (Axial, Sagittal, Coronal)</source>
        <translation>&amp;MPR + 3D (axiale, sagittale, coronale)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="560"/>
        <source>A&amp;xial Slice + 3D</source>
        <translation>Coupe a&amp;xiale + 3D</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="561"/>
        <source>Axial Samples and &amp;Reconstruction + 3D</source>
        <translation>Échantillons axiaux et &amp;reconstruction + 3D</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="563"/>
        <source>&amp;Window/Level</source>
        <translation>&amp;Fenêtre/niveau</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="565"/>
        <source>Lin&amp;k Cameras</source>
        <translation>&amp;Lier les caméras</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="566"/>
        <source>&amp;Orientation of Scans Without One…</source>
        <translation>&amp;Orientation des examens qui n’en ont pas…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="567"/>
        <source>&amp;Clipping…</source>
        <translation>&amp;Découpe…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="568"/>
        <source>Slice Shows the BT &amp;Reconstruction</source>
        <translation>La coupe montre la &amp;reconstruction BT</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="570"/>
        <source>The slice view last clicked shows the BT reconstruction of the first 3D view&apos;s filter instead of the scan&apos;s samples (R in a slice view)</source>
        <translation>La dernière vue de coupe cliquée montre la reconstruction BT par le filtre de la première vue 3D au lieu des échantillons du scan (R dans une vue de coupe)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="572"/>
        <source>&amp;Measure</source>
        <translation>&amp;Mesurer</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="573"/>
        <source>&amp;Cursor Only</source>
        <translation>&amp;Curseur seul</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="574"/>
        <source>&amp;Distance (two picks)</source>
        <translation>&amp;Distance (deux points)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="575"/>
        <source>&amp;Angle (three picks, at the second)</source>
        <translation>&amp;Angle (trois points, au deuxième)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="576"/>
        <source>Measurements</source>
        <translation>Mesures</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="577"/>
        <source>&amp;Remove</source>
        <translation>&amp;Supprimer</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="578"/>
        <source>Save Sessio&amp;n…</source>
        <translation>Enregistrer la sessio&amp;n…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="579"/>
        <source>Open Sess&amp;ion…</source>
        <translation>Ouvrir une sess&amp;ion…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="580"/>
        <source>Crop box and clip plane: the surfaces end exactly at them</source>
        <translation>Boîte et plan de découpe : les surfaces s’arrêtent exactement sur eux</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="581"/>
        <source>Flip or permute the axes of a scan whose file gives no orientation (its letters are marked with ?)</source>
        <translation>Retourner ou permuter les axes d’un examen sans orientation (ses lettres portent un ?)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="583"/>
        <source>&amp;About BTView</source>
        <translation>À &amp;propos de BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="584"/>
        <source>BTView &amp;User Guide</source>
        <translation>&amp;Guide de l’utilisateur de BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="585"/>
        <source>Controls</source>
        <translation>Commandes</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="586"/>
        <source>Main toolbar</source>
        <translation>Barre d’outils principale</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="588"/>
        <source>Open a scan file (%1)</source>
        <translation>Ouvrir un fichier d’examen (%1)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="589"/>
        <source>Open the built-in sample head CT</source>
        <translation>Ouvrir l’exemple intégré de scanner de la tête</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="590"/>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="591"/>
        <location filename="../app/btview/MainWindowActions.cpp" line="340"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="593"/>
        <source>Open a scan (Ctrl+O), a DICOM folder (Ctrl+Shift+O), drop a file here, or open the sample scan (Ctrl+Alt+O).</source>
        <translation>Ouvrez un examen (Ctrl+O) ou un dossier DICOM (Ctrl+Maj+O), déposez un fichier ici, ou ouvrez l’exemple (Ctrl+Alt+O).</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="619"/>
        <source>No translation for &apos;%1&apos;; using English.</source>
        <translation>Pas de traduction pour « %1 » ; l’anglais est utilisé.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowMessages.cpp" line="25"/>
        <source>Error: %1</source>
        <translation>Erreur : %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/MainWindowMessages.cpp" line="48"/>
        <source>%n import warnings (hover for all)</source>
        <translation>
            <numerusform>%n avertissement d’importation (tous dans l’info-bulle)</numerusform>
            <numerusform>%n avertissements d’importation (tous dans l’info-bulle)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowMessages.cpp" line="62"/>
        <source>OpenGL is software rendering here (%1): exact frames take seconds, drags show a preview. A GPU driver makes the views interactive.</source>
        <translation>OpenGL fait ici un rendu logiciel (%1) : les images exactes prennent des secondes, les glissements montrent un aperçu. Un pilote GPU rend les vues interactives.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="756"/>
        <source>The user guide is missing from this build.</source>
        <translation>Le guide de l’utilisateur manque dans cette version.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="762"/>
        <source>BTView User Guide</source>
        <translation>Guide de l’utilisateur de BTView</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="785"/>
        <source>GPU: %1 MiB</source>
        <translation>GPU : %1 Mio</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="790"/>
        <source>Memory: %1 MiB</source>
        <translation>Mémoire : %1 Mio</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="795"/>
        <source>Triangles: %1</source>
        <translation>Triangles : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="796"/>
        <source>Tetrahedra: %1</source>
        <translation>Tétraèdres : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindow.cpp" line="797"/>
        <source>Frame: %1 ms</source>
        <translation>Image : %1 ms</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="75"/>
        <source>%1: no such file or folder</source>
        <translation>%1 : fichier ou dossier introuvable</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="84"/>
        <source>Looking for DICOM series in %1</source>
        <translation>Recherche de séries DICOM dans %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="89"/>
        <source>Looking for DICOM series in %1…</source>
        <translation>Recherche de séries DICOM dans %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="119"/>
        <source>DICOM search in %1 cancelled</source>
        <translation>Recherche DICOM dans %1 annulée</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="128"/>
        <source>Skipped %1</source>
        <translation>Ignoré : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="321"/>
        <source>Marching cubes (VTK flying edges)</source>
        <translation>Marching cubes (flying edges de VTK)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="323"/>
        <source>(converting; showing the previous filter)</source>
        <translation>(conversion en cours ; le filtre précédent est affiché)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="340"/>
        <source>Rendering the screenshot…</source>
        <translation>Rendu de la capture…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="411"/>
        <source>Saved %1 (%2 × %3)</source>
        <translation>%1 enregistré (%2 × %3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="414"/>
        <source>screenshot: cannot write %1</source>
        <translation>capture : impossible d’écrire %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="421"/>
        <source>Screenshot cancelled; nothing was written.</source>
        <translation>Capture annulée ; rien n’a été écrit.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="429"/>
        <location filename="../app/btview/MainWindowSession.cpp" line="123"/>
        <source>Nothing to save yet: open a scan first.</source>
        <translation>Rien à enregistrer : ouvrez d’abord un examen.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="437"/>
        <source>Save screenshot</source>
        <translation>Enregistrer une capture</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="441"/>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="488"/>
        <source>Copy cancelled.</source>
        <translation>Copie annulée.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="493"/>
        <source>Copied the view to the clipboard.</source>
        <translation>La vue a été copiée dans le presse-papiers.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="493"/>
        <source>Copied the layout to the clipboard.</source>
        <translation>Disposition copiée dans le presse-papiers.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="21"/>
        <source>There is no scan to crop: a .btv file holds a converted volume, not its samples. Open the scan itself.</source>
        <translation>Il n’y a pas de scan à recadrer : un fichier .btv contient un volume converti, pas ses échantillons. Ouvrez le scan lui-même.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="31"/>
        <source>%1 (cropped to %2 × %3 × %4)</source>
        <translation>%1 (recadré à %2 × %3 × %4)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="36"/>
        <source>Cropping %1 to the samples %2</source>
        <translation>Recadrage de %1 aux échantillons %2</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="40"/>
        <source>Returning to the whole of %1</source>
        <translation>Retour à %1 en entier</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="65"/>
        <source>It is converted on demand: only the bricks its isosurfaces can meet.</source>
        <translation>Il est converti à la demande : seulement les briques que ses isosurfaces peuvent rencontrer.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="68"/>
        <source>This scan&apos;s whole conversion needs %1 of weights; this GPU holds %2.</source>
        <translation>La conversion entière de ce scan demande %1 de poids ; ce GPU contient %2.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="71"/>
        <source>This scan&apos;s whole conversion needs %1 of memory; %2 is free for it.</source>
        <translation>La conversion entière de ce scan demande %1 de mémoire ; %2 sont libres pour elle.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="74"/>
        <source>This scan&apos;s whole conversion has %1 of weights, more than the CPU ray caster converts whole (%2).</source>
        <translation>La conversion entière de ce scan a %1 de poids, plus que le lancer de rayons CPU ne convertit en entier (%2).</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="77"/>
        <source>on demand</source>
        <translation>à la demande</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="90"/>
        <source>Pruning off: every brick is uploaded</source>
        <translation>Élagage désactivé : chaque brique est chargée</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="92"/>
        <source>Pruning the bricks within %1 of the background</source>
        <translation>Élagage des briques à moins de %1 du fond</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="95"/>
        <source>Pruning with the automatic epsilon (1 % of the weight range)</source>
        <translation>Élagage avec l’epsilon automatique (1 % de la plage des poids)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="125"/>
        <source>Orientation of Scans Without One</source>
        <translation>Orientation des examens qui n’en ont pas</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="126"/>
        <source>Where the axes x, y and z of a scan whose file gives no orientation run, as patient directions (L/R, P/A, S/I; LPI: x to the left, y to the back, z downwards):</source>
        <translation>Direction des axes x, y et z d’un examen sans orientation, en directions patient (L/R, P/A, S/I ; LPI : x vers la gauche, y vers l’arrière, z vers le bas) :</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="141"/>
        <source>Scans whose files give no orientation are taken as %1</source>
        <translation>Les examens sans orientation sont lus comme %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="164"/>
        <source>Series</source>
        <translation>Série</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="164"/>
        <source>Abdomen</source>
        <translation>Abdomen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="165"/>
        <source>Brain</source>
        <translation>Cerveau</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="165"/>
        <source>Bone</source>
        <translation>Os</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="166"/>
        <source>Lung</source>
        <translation>Poumon</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="166"/>
        <source>From the histogram</source>
        <translation>D’après l’histogramme</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="170"/>
        <source>%1 (%2/%3)</source>
        <translation>%1 (%2/%3)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowRegion.cpp" line="215"/>
        <source>Open a scan first: the clipping is set within its box.</source>
        <translation>Ouvrez d’abord un examen : la découpe se règle dans sa boîte.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="500"/>
        <source>Nothing to export: open a scan and show an isosurface first.</source>
        <translation>Rien à exporter : ouvrez un examen et affichez une isosurface.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="519"/>
        <location filename="../app/btview/MainWindowActions.cpp" line="526"/>
        <source>Export isosurface mesh</source>
        <translation>Exporter le maillage de l’isosurface</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="529"/>
        <source>Meshes (*.stl *.ply *.obj);;STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</source>
        <translation>Maillages (*.stl *.ply *.obj);;STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="516"/>
        <source>Isosurface %1 at %2</source>
        <translation>Isosurface %1 à %2</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="33"/>
        <source>%1, about %2 s left</source>
        <translation>%1, encore environ %2 s</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="70"/>
        <source>Angle %1</source>
        <translation>Angle %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowConversion.cpp" line="71"/>
        <source>Distance %1</source>
        <translation>Distance %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="519"/>
        <source>Isosurface to export:</source>
        <translation>Isosurface à exporter :</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="534"/>
        <source>Exporting the isosurface at %1 to %2…</source>
        <translation>Export de l’isosurface à %1 vers %2…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="537"/>
        <source>Exporting the isosurface at %1…</source>
        <translation>Export de l’isosurface à %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="551"/>
        <source>Wrote %1 triangles to %2</source>
        <translation>%1 triangles écrits dans %2</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="558"/>
        <source>Open scan</source>
        <translation>Ouvrir un examen</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="559"/>
        <source>Scans (*.nrrd *.nhdr *.mhd *.mha *.nii *.nii.gz *.slc *.btv *.dcm *.raw *.img *.dat);;All files (*)</source>
        <translation>Examens (*.nrrd *.nhdr *.mhd *.mha *.nii *.nii.gz *.slc *.btv *.dcm *.raw *.img *.dat);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowActions.cpp" line="566"/>
        <source>Open DICOM folder</source>
        <translation>Ouvrir un dossier DICOM</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="45"/>
        <source>There is no scan to save a session of.</source>
        <translation>Il n’y a pas d’examen dont enregistrer la session.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="51"/>
        <source>session: cannot write %1</source>
        <translation>session : impossible d’écrire %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="54"/>
        <source>Saved the session to %1</source>
        <translation>Session enregistrée dans %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="61"/>
        <source>session %1: cannot read it</source>
        <translation>session %1 : illisible</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="74"/>
        <source>session %1: its scan %2 is missing; the views are unchanged</source>
        <translation>session %1 : son examen %2 est introuvable ; les vues sont inchangées</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="80"/>
        <source>Opening the session %1</source>
        <translation>Ouverture de la session %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="97"/>
        <source>Warning: the series opened for the session is not the one it was saved with (%1)</source>
        <translation>Avertissement : la série ouverte pour la session n’est pas celle avec laquelle elle a été enregistrée (%1)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="117"/>
        <source>Restored the session %1</source>
        <translation>Session %1 restaurée</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="127"/>
        <source>Save session</source>
        <translation>Enregistrer la session</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="129"/>
        <location filename="../app/btview/MainWindowSession.cpp" line="139"/>
        <source>BTView sessions (*.json)</source>
        <translation>Sessions BTView (*.json)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowSession.cpp" line="138"/>
        <source>Open session</source>
        <translation>Ouvrir une session</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="16"/>
        <source>Opening the series retrieved into %1</source>
        <translation>Ouverture de la série récupérée dans %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="21"/>
        <source>PACS: %1</source>
        <translation>PACS : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="35"/>
        <source>Nothing to send yet: open a scan first.</source>
        <translation>Rien à envoyer : ouvrez d’abord un examen.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="39"/>
        <source>A picture is still being sent to the PACS.</source>
        <translation>Une image est encore en cours d’envoi au PACS.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="43"/>
        <source>Send to PACS cancelled.</source>
        <translation>Envoi au PACS annulé.</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="56"/>
        <source>Cannot make the folder %1 for the sent pictures</source>
        <translation>Impossible de créer le dossier %1 des images envoyées</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="69"/>
        <source>Sending %1 to %2…</source>
        <translation>Envoi de %1 à %2…</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="74"/>
        <source>%1 (the picture is kept in %2)</source>
        <translation>%1 (l’image est conservée dans %2)</translation>
    </message>
    <message>
        <location filename="../app/btview/MainWindowPacs.cpp" line="78"/>
        <source>Sent %1 to %2.</source>
        <translation>%1 envoyé à %2.</translation>
    </message>
</context>
<context>
    <name>btview::PacsDialog</name>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="42"/>
        <source>Open from PACS</source>
        <translation>Ouvrir depuis le PACS</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="43"/>
        <source>DICOM node</source>
        <translation>Nœud DICOM</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="61"/>
        <source>off (C-GET)</source>
        <translation>désactivé (C-GET)</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="62"/>
        <source>Retrieve by C-MOVE to our own storage SCP on this port; the server must know our AE title with this computer&apos;s address and the port</source>
        <translation>Récupérer par C-MOVE vers notre propre SCP de stockage sur ce port ; le serveur doit connaître notre titre AE avec l’adresse de cet ordinateur et le port</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="64"/>
        <source>Test Connection</source>
        <translation>Tester la connexion</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="68"/>
        <source>Add Node</source>
        <translation>Ajouter un nœud</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="70"/>
        <source>Remove Node</source>
        <translation>Retirer le nœud</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="76"/>
        <source>Node:</source>
        <translation>Nœud :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="82"/>
        <source>AE title:</source>
        <translation>Titre AE :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="83"/>
        <source>Host:</source>
        <translation>Hôte :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="84"/>
        <source>Port:</source>
        <translation>Port :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="85"/>
        <source>Our AE title:</source>
        <translation>Notre titre AE :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="86"/>
        <source>C-MOVE to our port:</source>
        <translation>C-MOVE vers notre port :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="89"/>
        <location filename="../app/btview/PacsDialog.cpp" line="106"/>
        <source>Search</source>
        <translation>Rechercher</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="93"/>
        <source>DOE^JANE, or with * and ?</source>
        <translation>DUPONT^JEANNE, ou avec * et ?</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="98"/>
        <source>YYYYMMDD-YYYYMMDD (either may be left out)</source>
        <translation>AAAAMMJJ-AAAAMMJJ (l’une ou l’autre peut manquer)</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="109"/>
        <source>Patient name:</source>
        <translation>Nom du patient :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="110"/>
        <source>Patient ID:</source>
        <translation>ID du patient :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="111"/>
        <source>Study dates:</source>
        <translation>Dates d’étude :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="112"/>
        <source>Modality:</source>
        <translation>Modalité :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="113"/>
        <source>Accession number:</source>
        <translation>Numéro d’accès :</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Patient / series</source>
        <translation>Patient / série</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>ID / modality</source>
        <translation>ID / modalité</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Images</source>
        <translation>Images</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="119"/>
        <source>Description</source>
        <translation>Description</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="123"/>
        <source>Retrieve and Open</source>
        <translation>Récupérer et ouvrir</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="126"/>
        <source>Cancel Retrieve</source>
        <translation>Annuler la récupération</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="242"/>
        <source>Testing the connection to %1…</source>
        <translation>Test de la connexion à %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="244"/>
        <source>%1 answers.</source>
        <translation>%1 répond.</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="261"/>
        <source>Study dates: write YYYYMMDD-YYYYMMDD, not &apos;%1&apos;.</source>
        <translation>Dates d’étude : écrivez AAAAMMJJ-AAAAMMJJ, pas « %1 ».</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="268"/>
        <source>Searching %1…</source>
        <translation>Recherche dans %1…</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/PacsDialog.cpp" line="276"/>
        <source>%n studies</source>
        <translation>
            <numerusform>%n étude</numerusform>
            <numerusform>%n études</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/PacsDialog.cpp" line="277"/>
        <source>%n series</source>
        <translation>
            <numerusform>%n série</numerusform>
            <numerusform>%n séries</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="295"/>
        <source>Retrieving series %1 from %2…</source>
        <translation>Récupération de la série %1 depuis %2…</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="301"/>
        <source>Series %1 is in the cache.</source>
        <translation>La série %1 est dans le cache.</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="315"/>
        <source>Series %1: %2 images (%3 received).</source>
        <translation>Série %1 : %2 images (%3 reçues).</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="338"/>
        <source>Failed: %1</source>
        <translation>Échec : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/PacsDialog.cpp" line="357"/>
        <source>Series %1</source>
        <translation>Série %1</translation>
    </message>
</context>
<context>
    <name>btview::RawDialog</name>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="23"/>
        <source>Read raw volume</source>
        <translation>Lire un volume brut</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="27"/>
        <source>%1 (%2 bytes)</source>
        <translation>%1 (%2 octets)</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="43"/>
        <source>Dimensions (x, y, z):</source>
        <translation>Dimensions (x, y, z) :</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="49"/>
        <source>Sample type:</source>
        <translation>Type d’échantillon :</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="51"/>
        <source>Little endian</source>
        <translation>Petit-boutiste</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="51"/>
        <source>Big endian</source>
        <translation>Gros-boutiste</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="52"/>
        <source>Byte order:</source>
        <translation>Ordre des octets :</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="53"/>
        <source>Spacing (mm):</source>
        <translation>Espacement (mm) :</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="56"/>
        <source>Header bytes to skip:</source>
        <translation>Octets d’en-tête à ignorer :</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="87"/>
        <source>The size matches the file.</source>
        <translation>La taille correspond au fichier.</translation>
    </message>
    <message>
        <location filename="../app/btview/RawDialog.cpp" line="88"/>
        <source>This needs %1 bytes, the file has %2.</source>
        <translation>Il faut %1 octets, le fichier en a %2.</translation>
    </message>
</context>
<context>
    <name>btview::RegionDialog</name>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="21"/>
        <source>Crop and Pruning</source>
        <translation>Recadrage et élagage</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="24"/>
        <source>Crop: the samples to keep</source>
        <translation>Recadrage : les échantillons à garder</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="26"/>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="27"/>
        <source>To</source>
        <translation>À</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>x (columns)</source>
        <translation>x (colonnes)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>y (rows)</source>
        <translation>y (lignes)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="29"/>
        <source>z (slices)</source>
        <translation>z (coupes)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="54"/>
        <source>Whole Scan</source>
        <translation>Scan entier</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="64"/>
        <source>Near-background pruning</source>
        <translation>Élagage près du fond</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="66"/>
        <source>Leave out bricks whose weights all lie within epsilon of the background</source>
        <translation>Omettre les briques dont tous les poids sont à moins d’epsilon du fond</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="70"/>
        <source>Automatic epsilon (1 % of the weight range)</source>
        <translation>Epsilon automatique (1 % de la plage des poids)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="86"/>
        <source>Epsilon (scan units)</source>
        <translation>Epsilon (unités du scan)</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="87"/>
        <source>A larger epsilon, or a crop, leaves more of the volume off the GPU. Isosurfaces within the pruned band are drawn from an unpruned upload.</source>
        <translation>Un epsilon plus grand, ou un recadrage, laisse plus du volume hors du GPU. Les isosurfaces dans la bande élaguée sont dessinées depuis un chargement non élagué.</translation>
    </message>
    <message>
        <location filename="../app/btview/RegionDialog.cpp" line="107"/>
        <source>%1 samples, %2 mm</source>
        <translation>%1 échantillons, %2 mm</translation>
    </message>
</context>
<context>
    <name>btview::RenderWorker</name>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="52"/>
        <source>OpenGL: there is no context to share with the views (the application must set Qt::AA_ShareOpenGLContexts before it starts)</source>
        <translation>OpenGL : aucun contexte à partager avec les vues (l’application doit activer Qt::AA_ShareOpenGLContexts avant de démarrer)</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="58"/>
        <source>OpenGL: could not create a context shared with the views</source>
        <translation>OpenGL : impossible de créer un contexte partagé avec les vues</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="63"/>
        <source>OpenGL: BTView needs OpenGL 4.3 core; this driver gives %1</source>
        <translation>OpenGL : BTView nécessite OpenGL 4.3 core ; ce pilote fournit %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="387"/>
        <source>No volume is shown.</source>
        <translation>Aucun volume n’est affiché.</translation>
    </message>
    <message>
        <location filename="../app/workstation/RenderWorker.cpp" line="501"/>
        <source>The GPU cannot take this view&apos;s volume, so the CPU ray caster draws it (the same image): %1</source>
        <translation>Le GPU ne peut pas prendre le volume de cette vue ; le lancer de rayons CPU le dessine (la même image) : %1</translation>
    </message>
</context>
<context>
    <name>btview::ScreenshotDialog</name>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="14"/>
        <source>Save screenshot</source>
        <translation>Enregistrer une capture</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="18"/>
        <source>The active view</source>
        <translation>La vue active</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="18"/>
        <source>The whole layout</source>
        <translation>Toute la disposition</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="19"/>
        <source>Show:</source>
        <translation>Montrer :</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="22"/>
        <source>Window size</source>
        <translation>Taille de la fenêtre</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="22"/>
        <source>Chosen size</source>
        <translation>Taille choisie</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="23"/>
        <source>Size:</source>
        <translation>Taille :</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="35"/>
        <source>Width × height:</source>
        <translation>Largeur × hauteur :</translation>
    </message>
    <message>
        <location filename="../app/btview/ScreenshotDialog.cpp" line="36"/>
        <source>Transparent background</source>
        <translation>Arrière-plan transparent</translation>
    </message>
</context>
<context>
    <name>btview::SeriesDialog</name>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="50"/>
        <source>Choose a series</source>
        <translation>Choisir une série</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/btview/SeriesDialog.cpp" line="53"/>
        <source>%1 holds %n series.</source>
        <translation>
            <numerusform>%1 contient %n série.</numerusform>
            <numerusform>%1 contient %n séries.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Preview</source>
        <translation>Aperçu</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Modality</source>
        <translation>Modalité</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Description</source>
        <translation>Description</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="59"/>
        <source>Series</source>
        <translation>Série</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Date and time</source>
        <translation>Date et heure</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="60"/>
        <source>Spacing (mm)</source>
        <translation>Espacement (mm)</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Slices</source>
        <translation>Coupes</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Notes</source>
        <translation>Remarques</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="61"/>
        <source>Patient ID</source>
        <translation>ID patient</translation>
    </message>
    <message>
        <location filename="../app/btview/SeriesDialog.cpp" line="74"/>
        <source>%1 (volume %2 of %3: %4)</source>
        <translation>%1 (volume %2 sur %3 : %4)</translation>
    </message>
</context>
<context>
    <name>btview::SliceRender</name>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="239"/>
        <source>Axial</source>
        <translation>Axiale</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="240"/>
        <source>Coronal</source>
        <translation>Coronale</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="241"/>
        <source>Sagittal</source>
        <translation>Sagittale</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="253"/>
        <source>BT reconstruction (dimmed: samples, not converted)</source>
        <translation>Reconstruction BT (assombri : échantillons, non convertis)</translation>
    </message>
    <message>
        <location filename="../app/workstation/SliceRender.cpp" line="257"/>
        <source>BT reconstruction</source>
        <translation>Reconstruction BT</translation>
    </message>
</context>
<context>
    <name>btview::SurfacePresets</name>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="11"/>
        <source>Skin</source>
        <translation>Peau</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="13"/>
        <source>Bone</source>
        <translation>Os</translation>
    </message>
    <message>
        <location filename="../app/workstation/SurfacePresets.cpp" line="15"/>
        <source>Skin over bone</source>
        <translation>Peau sur os</translation>
    </message>
</context>
<context>
    <name>btview::ViewWidget</name>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="268"/>
        <source>Refining: %1 % drawn</source>
        <translation>Affinage : %1 % dessiné</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="272"/>
        <source>Preview (flying edges); its bricks are not converted</source>
        <translation>Aperçu (flying edges) ; ses briques ne sont pas converties</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="274"/>
        <source>Preview (flying edges); the exact image follows</source>
        <translation>Aperçu (flying edges) ; l’image exacte suit</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="275"/>
        <source>Preview (flying edges); exact image when you let go</source>
        <translation>Aperçu (flying edges) ; image exacte au relâchement</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="277"/>
        <source>Updating…</source>
        <translation>Mise à jour…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="286"/>
        <source>Converting %1 (%2)…</source>
        <translation>Conversion de %1 (%2)…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="289"/>
        <source>This view cannot draw: %1</source>
        <translation>Cette vue ne peut pas dessiner : %1</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="295"/>
        <source>Rendering…</source>
        <translation>Rendu en cours…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="296"/>
        <source>Rendering %1…</source>
        <translation>Rendu de %1…</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="426"/>
        <source>screenshot: no volume is shown</source>
        <translation>capture : aucun volume n’est affiché</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="429"/>
        <source>screenshot: %1x%2 is outside 1..16384</source>
        <translation>capture : %1×%2 sort de 1..16384</translation>
    </message>
    <message>
        <location filename="../app/btview/ViewWidget.cpp" line="433"/>
        <source>screenshot: the renderer has stopped</source>
        <translation>capture : le moteur de rendu s’est arrêté</translation>
    </message>
</context>
<context>
    <name>btview::WorkstationModel</name>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="82"/>
        <source>filter %1</source>
        <translation>filtre %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="84"/>
        <source>isovalue</source>
        <translation>isovaleur</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="86"/>
        <source>isosurfaces</source>
        <translation>isosurfaces</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="87"/>
        <source>view settings</source>
        <translation>réglages de la vue</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="100"/>
        <source>window %1/%2</source>
        <translation>fenêtre %1/%2</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="184"/>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="232"/>
        <source>Loaded %1: %2 × %3 × %4 samples, values %5 … %6</source>
        <translation>%1 chargé : %2 × %3 × %4 échantillons, valeurs %5 … %6</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="253"/>
        <location filename="../app/workstation/WorkstationModel.cpp" line="355"/>
        <source>Warning: %1</source>
        <translation>Avertissement : %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="268"/>
        <source>Showing the preview of %1 while its bricks are converted</source>
        <translation>Aperçu de %1 pendant la conversion de ses briques</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="270"/>
        <source>Showing the preview of %1, and its exact surfaces as its bricks are converted</source>
        <translation>Aperçu de %1 affiché, puis ses surfaces exactes à mesure que ses briques sont converties</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="358"/>
        <source>Cancelled; %1 shows its preview, without the exact image (any change of an isovalue or the filter converts it)</source>
        <translation>Annulé ; %1 montre son aperçu, sans l’image exacte (tout changement d’isovaleur ou de filtre la convertit)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="362"/>
        <source>Cancelled; the views are unchanged.</source>
        <translation>Annulé ; les vues sont inchangées.</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="390"/>
        <source>Converted with %1 on demand: %2 of %3 bricks, %4 MiB of weights (%5)</source>
        <translation>Converti avec %1 à la demande : %2 briques sur %3, %4 Mio de poids (%5)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="397"/>
        <source>Dropped %1 bricks, the least recently used, to stay within the memory budget</source>
        <translation>%1 briques abandonnées, les moins récemment utilisées, pour rester dans le budget mémoire</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="400"/>
        <source>Converted with %1: %2 MiB of weights (%3)</source>
        <translation>Converti avec %1 : %2 Mio de poids (%3)</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="455"/>
        <source>Converting the bricks for the isovalues %1</source>
        <translation>Conversion des briques pour les isovaleurs %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="462"/>
        <source>%1 holds a volume that is already converted; open the original scan to use another filter.</source>
        <translation>%1 contient un volume déjà converti ; ouvrez l’examen d’origine pour utiliser un autre filtre.</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="538"/>
        <source>clipping</source>
        <translation>découpe</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="652"/>
        <source>angle %1</source>
        <translation>angle %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="653"/>
        <source>distance %1</source>
        <translation>distance %1</translation>
    </message>
    <message>
        <location filename="../app/workstation/WorkstationModel.cpp" line="663"/>
        <source>remove %1</source>
        <translation>supprimer %1</translation>
    </message>
</context>
</TS>
