<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>AnimationExport</name>
    <message>
        <location filename="../widgets/fieldview/animation_export.cpp" line="+55"/>
        <source>&apos;%1&apos; is not a step range A..B (e.g. 0..40)</source>
        <translation>„%1“ ist kein Schrittbereich A..B (z. B. 0..40)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1..%2 runs backwards: the first step comes first</source>
        <translation>%1..%2 läuft rückwärts: der erste Schritt kommt zuerst</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>There is no view &apos;%1&apos; (%2)</source>
        <translation>Es gibt keine Ansicht „%1“ (%2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Steps %1..%2 are not among the Fill panel&apos;s steps 0..%3</source>
        <translation>Die Schritte %1..%2 gehören nicht zu den Schritten 0..%3 des Füllbereichs</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 frames per second is not 1..%2</source>
        <translation>%1 Bilder pro Sekunde liegt nicht in 1..%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The 3-D view needs OpenGL, which the &quot;%1&quot; platform has not (run under xvfb-run with QT_QPA_PLATFORM=xcb)</source>
        <translation>Die 3-D-Ansicht braucht OpenGL, das die Plattform „%1“ nicht hat (unter xvfb-run mit QT_QPA_PLATFORM=xcb starten)</translation>
    </message>
</context>
<context>
    <name>AnimationWriter</name>
    <message>
        <location filename="../widgets/export/animation_writer.cpp" line="+40"/>
        <source>%1: an animation is a .gif or an .mp4 file</source>
        <translation>%1: eine Animation ist eine .gif- oder .mp4-Datei</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1: der Ordner %2 existiert nicht</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: there is no picture to animate</source>
        <translation>%1: es gibt kein Bild zum Animieren</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: cannot write frame %2</source>
        <translation>%1: Bild %2 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: cannot finish the file</source>
        <translation>%1: die Datei kann nicht abgeschlossen werden</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: cannot replace the file</source>
        <translation>%1: die Datei kann nicht ersetzt werden</translation>
    </message>
    <message>
        <location filename="../widgets/export/gif_writer.cpp" line="+99"/>
        <location line="+6"/>
        <location line="+51"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/export/mp4_writer.cpp" line="+44"/>
        <source>%1: OpenCV&apos;s video writer has no MP4 encoder (FFmpeg&apos;s H.264 or MPEG-4)</source>
        <translation>%1: OpenCVs Video-Schreiber hat keinen MP4-Encoder (H.264 oder MPEG-4 von FFmpeg)</translation>
    </message>
</context>
<context>
    <name>CompareCsv</name>
    <message>
        <location filename="../widgets/compare/compare_csv.cpp" line="+65"/>
        <location line="+5"/>
        <location line="+3"/>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>CompareEntry</name>
    <message>
        <location filename="../widgets/compare/compare_entry.cpp" line="+49"/>
        <source>Bulldozer (exact)</source>
        <translation>Bulldozer (exakt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bulldozer (%1)</source>
        <translation>Bulldozer (%1)</translation>
    </message>
</context>
<context>
    <name>CompareFigure</name>
    <message>
        <location filename="../widgets/compare/compare_figure.cpp" line="+27"/>
        <source>Planner comparison</source>
        <translation>Planervergleich</translation>
    </message>
</context>
<context>
    <name>CompareRow</name>
    <message>
        <location filename="../widgets/compare/compare_row.cpp" line="+58"/>
        <source>Success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No path</source>
        <translation>Kein Pfad</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start invalid</source>
        <translation>Start ungültig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Goal invalid</source>
        <translation>Ziel ungültig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trapped</source>
        <translation>Gefangen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Too narrow</source>
        <translation>Zu eng</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Timed out</source>
        <translation>Zeitüberschreitung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid parameters</source>
        <translation>Ungültige Parameter</translation>
    </message>
</context>
<context>
    <name>ConstructionStep</name>
    <message>
        <location filename="../widgets/fieldview/construction_step_text.cpp" line="+45"/>
        <source>Descent %1 of %2: </source>
        <translation>Abstieg %1 von %2: </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>block %1 (%2) is stuck: none of its %3 passable neighbours is lower. The fallback finishes the path with a grid Dijkstra.</source>
        <translation>Block %1 (%2) steckt fest: keiner seiner %3 passierbaren Nachbarn liegt tiefer. Die Rückfallebene beendet den Pfad mit einem Raster-Dijkstra.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>block %1 (%2) -&gt; block %3 (%4): the lowest of its %5 passable neighbours</source>
        <translation>Block %1 (%2) -&gt; Block %3 (%4): der tiefste seiner %5 passierbaren Nachbarn</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>, the goal&apos;s block</source>
        <translation>, der Zielblock</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Block %1 (search %2 of %3)</source>
        <translation>Block %1 (Suche %2 von %3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>: no allowed pixel in this block, no point chosen</source>
        <translation>: kein zulässiges Pixel in diesem Block, kein Punkt gewählt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>, %1 initialisation: %2 agents at random, best %3 at %4</source>
        <translation>, %1-Initialisierung: %2 zufällige Agenten, bester Wert %3 bei %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, %1 round %2 of %3: best %4 at %5 after %6 evaluations</source>
        <translation>, %1 Runde %2 von %3: bester Wert %4 bei %5 nach %6 Auswertungen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>. The block&apos;s point: %1 (potential %2)</source>
        <translation>. Der Punkt des Blocks: %1 (Potential %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Detour %1 of %2, %3 -&gt; %4</source>
        <translation>Umweg %1 von %2, %3 -&gt; %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>: kept straight</source>
        <translation>: gerade belassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, window %1 of %2 (%3 x %4 px), %5 pixels expanded: </source>
        <translation>, Fenster %1 von %2 (%3 x %4 px), %5 Pixel expandiert: </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no way inside the window; it grows</source>
        <translation>kein Weg innerhalb des Fensters; es wächst</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>found one of cost %1 px, but a way leaving the window could cost as little as %2 px; it grows</source>
        <translation>einer mit Kosten %1 px gefunden, aber ein Weg, der das Fenster verlässt, könnte nur %2 px kosten; es wächst</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the straight segment is free and no detour costs less: kept straight</source>
        <translation>das gerade Segment ist frei und kein Umweg kostet weniger: gerade belassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the detour (%1 px) is shorter than any way leaving the window (at least %2 px)</source>
        <translation>der Umweg (%1 px) ist kürzer als jeder Weg, der das Fenster verlässt (mindestens %2 px)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the detour (%1 px), searched over the whole map</source>
        <translation>der Umweg (%1 px), über die ganze Karte gesucht</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Taut path (not in the paper): pulled tight round the corners in its corridor, %1 px before, %2 px after, %3 px shorter (%4 waypoints moved)</source>
        <translation>Gespannter Pfad (nicht im Paper): um die Ecken in seinem Korridor straff gezogen, vorher %1 px, nachher %2 px, %3 px kürzer (%4 Wegpunkte verschoben)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Shortcut %1 of %2 (pass %3): %4 dropped, %5 and %6 see each other</source>
        <translation>Abkürzung %1 von %2 (Durchlauf %3): %4 weggelassen, %5 und %6 sehen einander</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the pack follows its three best wolves, alpha, beta and delta</source>
        <translation>das Rudel folgt seinen drei besten Wölfen, Alpha, Beta und Delta</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>each particle is pulled to its own best and to the swarm&apos;s best</source>
        <translation>jedes Partikel wird zu seinem eigenen Bestwert und zum Bestwert des Schwarms gezogen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the fittest individuals breed and the elite survives</source>
        <translation>die fittesten Individuen pflanzen sich fort und die Elite überlebt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the bees search around the best food sources</source>
        <translation>die Bienen suchen um die besten Futterquellen herum</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>every pixel centre of the block is valued</source>
        <translation>jeder Pixelmittelpunkt des Blocks wird bewertet</translation>
    </message>
</context>
<context>
    <name>DocumentFiles</name>
    <message>
        <location filename="../widgets/document/document_files.cpp" line="+46"/>
        <source>The start %1 lies in an obstacle.</source>
        <translation>Der Start %1 liegt in einem Hindernis.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The goal %1 lies in an obstacle.</source>
        <translation>Das Ziel %1 liegt in einem Hindernis.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The goal %1 equals the start.</source>
        <translation>Das Ziel %1 ist gleich dem Start.</translation>
    </message>
</context>
<context>
    <name>DocumentRobot</name>
    <message>
        <location filename="../widgets/document/document_robot.cpp" line="+58"/>
        <source>Point robot (the paper)</source>
        <translation>Punktroboter (wie im Paper)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pioneer 3-DX</source>
        <translation>Pioneer 3-DX</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Custom</source>
        <translation>Eigener</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1, radius %2 m</source>
        <translation>%1, Radius %2 m</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>, clearance %1 m</source>
        <translation>, Abstand %1 m</translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <location filename="../widgets/export/figure_export.cpp" line="+31"/>
        <source>could not encode the PNG image</source>
        <translation>das PNG-Bild konnte nicht kodiert werden</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>unknown image format &apos;.%1&apos; (use .png, .svg or .pdf)</source>
        <translation>unbekanntes Bildformat „.%1“ (verwenden Sie .png, .svg oder .pdf)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the figure is empty (0 x 0 pixels)</source>
        <translation>die Abbildung ist leer (0 x 0 Pixel)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF-Dokument (*.pdf)</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../widgets/mainwindow/main_window_files.cpp" line="+49"/>
        <source>Maps and scenarios (*.yaml *.yml *.png *.pgm *.ppm *.bmp *.jpg *.jpeg *.tif *.tiff *.map);;All files (*)</source>
        <translation>Karten und Szenarien (*.yaml *.yml *.png *.pgm *.ppm *.bmp *.jpg *.jpeg *.tif *.tiff *.map);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>ParameterChoice</name>
    <message>
        <location filename="../widgets/common/parameter_names.cpp" line="+73"/>
        <source>Paper&apos;s ramp</source>
        <translation>Paper-Rampe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Priority-Flood</source>
        <translation>Priority-Flood</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Literal ramp</source>
        <translation>Wörtliche Rampe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free space</source>
        <translation>Freier Raum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>GWO (grey wolves)</source>
        <translation>GWO (Graue Wölfe)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PSO (particle swarm)</source>
        <translation>PSO (Partikelschwarm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GA (genetic algorithm)</source>
        <translation>GA (genetischer Algorithmus)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ABC (bee colony)</source>
        <translation>ABC (Bienenkolonie)</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Geometric (8 neighbours)</source>
        <translation>Geometrisch (8 Nachbarn)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exact (every pixel)</source>
        <translation>Exakt (jedes Pixel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Full</source>
        <translation>Vollständig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s only</source>
        <translation>Nur die des Papers</translation>
    </message>
</context>
<context>
    <name>ParameterName</name>
    <message>
        <location line="-54"/>
        <source>Block size</source>
        <translation>Blockgröße</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill</source>
        <translation>Auffüllen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block neighbours</source>
        <translation>Blocknachbarn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optimizer</source>
        <translation>Optimierer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Population</source>
        <translation>Population</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random seed</source>
        <translation>Zufalls-Seed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot radius</source>
        <translation>Roboterradius</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clearance</source>
        <translation>Abstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortcuts</source>
        <translation>Abkürzungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Taut path</source>
        <translation>Gespannter Pfad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Corridor check</source>
        <translation>Korridorprüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re-route in clutter</source>
        <translation>Neuführung im Gewirr</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stages</source>
        <translation>Stufen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dijkstra fallback</source>
        <translation>Dijkstra als Rückfall</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detour margin</source>
        <translation>Umwegrand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Attraction</source>
        <translation>Anziehung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Repulsion</source>
        <translation>Abstoßung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Obstacle width (sigma)</source>
        <translation>Hindernisbreite (Sigma)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step length</source>
        <translation>Schrittlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most steps</source>
        <translation>Höchstens Schritte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adapt</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most adaptations</source>
        <translation>Höchstens Anpassungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance</source>
        <translation>Toleranz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Relaxation (omega)</source>
        <translation>Relaxation (Omega)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>Stichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optimisation time</source>
        <translation>Optimierungszeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Range</source>
        <translation>Reichweite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Goal bias</source>
        <translation>Zielneigung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most samples</source>
        <translation>Höchstens Stichproben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simplify</source>
        <translation>Vereinfachen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Grid resolution</source>
        <translation>Gitterauflösung</translation>
    </message>
</context>
<context>
    <name>ParametersPanel</name>
    <message>
        <location filename="../widgets/panels/parameters_panel.cpp" line="+41"/>
        <source>
Range %L1 to %L2, default %3</source>
        <translation>
Bereich %L1 bis %L2, Standard %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+5"/>
        <source>
Default %1</source>
        <translation>
Standard %1</translation>
    </message>
</context>
<context>
    <name>PathExport</name>
    <message>
        <location filename="../widgets/export/path_export.cpp" line="+85"/>
        <source>a mission file is in latitude / longitude: give the map its geodetic datum first (Edit &gt; Geodetic Datum...)</source>
        <translation>eine Missionsdatei verwendet Breite / Länge: geben Sie der Karte zuerst ihr geodätisches Datum (Bearbeiten &gt; Geodätisches Datum...)</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>unknown path format &apos;.%1&apos; (use .csv, .json, .yaml, .plan or .waypoints)</source>
        <translation>unbekanntes Pfadformat „.%1“ (verwenden Sie .csv, .json, .yaml, .plan oder .waypoints)</translation>
    </message>
</context>
<context>
    <name>PlanSummary</name>
    <message>
        <location filename="../widgets/planning/plan_summary.cpp" line="+28"/>
        <source>invalid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>in obstacle</source>
        <translation>im Hindernis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>outside the map</source>
        <translation>außerhalb der Karte</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>; clearance %L1 m at %2, wanted %L3 m: %4</source>
        <translation>; Abstand %L1 m bei %2, gewünscht %L3 m: %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>met</source>
        <translation>erreicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not met</source>
        <translation>nicht erreicht</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+71"/>
        <source>No path</source>
        <translation>Kein Pfad</translation>
    </message>
    <message>
        <location line="-69"/>
        <source>Start %1 %2</source>
        <translation>Start %1 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Goal %1 %2</source>
        <translation>Ziel %1 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trapped at %1</source>
        <translation>Gefangen bei %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+65"/>
        <source>Trapped</source>
        <translation>Gefangen</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%L1 m in %L2 ms</source>
        <translation>%L1 m in %L2 ms</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, clearance not met</source>
        <translation>, Abstand nicht eingehalten</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Too narrow: needs %L1 m</source>
        <translation>Zu eng: braucht %L1 m</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>%L1 px (%L2 m) in %L3 ms</source>
        <translation>%L1 px (%L2 m) in %L3 ms</translation>
    </message>
    <message>
        <location line="-18"/>
        <location line="+59"/>
        <source>Too narrow</source>
        <translation>Zu eng</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>Too narrow for the robot: the passage at %1 is %L2 m wide, the robot needs %L3 m</source>
        <translation>Zu eng für den Roboter: der Durchgang bei %1 ist %L2 m breit, der Roboter braucht %L3 m</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+59"/>
        <source>Timed out</source>
        <translation>Zeitüberschreitung</translation>
    </message>
    <message>
        <location line="-57"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+57"/>
        <source>Invalid parameters</source>
        <translation>Ungültige Parameter</translation>
    </message>
</context>
<context>
    <name>PlannerName</name>
    <message>
        <location filename="../widgets/common/parameter_names.cpp" line="-45"/>
        <source>Bulldozer</source>
        <translation>Bulldozer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A*</source>
        <translation>A*</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fluid</source>
        <translation>Fluid</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>APF</source>
        <translation>APF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive APF</source>
        <translation>Adaptives APF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PRM</source>
        <translation>PRM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RRT</source>
        <translation>RRT</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RRT*</source>
        <translation>RRT*</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RRT-Connect</source>
        <translation>RRT-Connect</translation>
    </message>
</context>
<context>
    <name>PlannerText</name>
    <message>
        <location filename="../widgets/planning/planner_texts.cpp" line="+16"/>
        <source>Potential field in blocks, local minima backfilled with a ramp, block descent with Grey Wolf Optimization, Dijkstra detours and shortcuts.
The Bulldozer technique (shared/paper/bulldozer-paper.tex).</source>
        <translation>Potentialfeld in Blöcken, lokale Minima mit einer Rampe aufgefüllt, Blockabstieg mit Grey Wolf Optimization, Dijkstra-Umwege und Abkürzungen.
Die Bulldozer-Technik (shared/paper/bulldozer-paper.tex).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>block size s in pixels</source>
        <translation>Blockgröße s in Pixeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>backfill: paper (the paper&apos;s ramp, terminating), flood (Priority-Flood with epsilon) or literal (the published ramp taken literally: stops where it cycles)</source>
        <translation>Auffüllen: paper (die Rampe des Papers, terminierend), flood (Priority-Flood mit Epsilon) oder literal (die veröffentlichte Rampe wörtlich genommen: hält an, wo sie zyklisch wird)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>block neighbours: free (joined by free space) or geometric (the paper&apos;s 8 neighbours)</source>
        <translation>Blocknachbarn: free (durch freien Raum verbunden) oder geometric (die 8 Nachbarn des Papers)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>how the point inside each block is chosen</source>
        <translation>wie der Punkt in jedem Block gewählt wird</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>optimizer population (wolves, particles, ...)</source>
        <translation>Population des Optimierers (Wölfe, Partikel, ...)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>optimizer iterations per block</source>
        <translation>Iterationen des Optimierers je Block</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>random seed: same seed, same path</source>
        <translation>Zufallsstartwert: gleicher Startwert, gleicher Pfad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>robot radius in metres (obstacles inflated)</source>
        <translation>Roboterradius in Metern (Hindernisse werden vergrößert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>metres beyond the robot radius the path keeps from obstacles where the map has room</source>
        <translation>Meter über den Roboterradius hinaus, die der Pfad von Hindernissen hält, wo die Karte Platz hat</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>drop waypoints whose neighbours see each other</source>
        <translation>Wegpunkte weglassen, deren Nachbarn einander sehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>after the shortcuts, pull the path taut around the obstacle corners in its own corridor (not in the paper)</source>
        <translation>nach den Abkürzungen den Pfad in seinem eigenen Korridor straff um die Hindernisecken ziehen (nicht im Paper)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>after the taut path, replace each stretch of six waypoints by the grid&apos;s shortest path between its ends in its box, pulled taut, when shorter: shorter paths in clutter, slower (not in the paper)</source>
        <translation>nach dem gespannten Pfad jeden Abschnitt aus sechs Wegpunkten durch den kürzesten Rasterpfad zwischen seinen Enden in seinem Rechteck ersetzen, gespannt, wenn er kürzer ist: kürzere Pfade zwischen dichten Hindernissen, langsamer (nicht im Paper)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>after the descent, find a near-shortest chain of blocks (weighted A* on the block graph); when the descent&apos;s chain is more than 3% longer, build the path through that one instead, and when it is less than 10% longer, through both, keeping the shorter (not in the paper)</source>
        <translation>nach dem Abstieg eine nahezu kürzeste Blockkette suchen (gewichtetes A* auf dem Blockgraphen); ist die Kette des Abstiegs mehr als 3 % länger, den Pfad stattdessen durch jene bauen, ist sie weniger als 10 % länger, durch beide und den kürzeren behalten (nicht im Paper)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>full (the paper&apos;s stages, the corridor check and the taut path) or paper (exactly the paper&apos;s construction: no corridor check, no taut path, whatever --corridor and --taut say)</source>
        <translation>full (die Stufen des Papers, die Korridorprüfung und der gespannte Pfad) oder paper (genau die Konstruktion des Papers: keine Korridorprüfung, kein gespannter Pfad, unabhängig von --corridor und --taut)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>if the block descent is stuck, finish with a grid Dijkstra (reported in diagnostics)</source>
        <translation>bleibt der Blockabstieg stecken, mit einem Raster-Dijkstra beenden (in der Diagnose vermerkt)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>first detour window margin in blocks (it grows until the detour is the shortest)</source>
        <translation>Rand des ersten Umwegfensters in Blöcken (er wächst, bis der Umweg der kürzeste ist)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>field: a, attraction per pixel</source>
        <translation>Feld: a, Anziehung je Pixel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>field: b, height of one obstacle bump</source>
        <translation>Feld: b, Höhe einer Hindernisbeule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>field: Gaussian width sx = sy in pixels</source>
        <translation>Feld: Gauß-Breite sx = sy in Pixeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8-connected A* with the octile heuristic, no corner cutting, on a resampled grid.
Hart, Nilsson and Raphael 1968; lengths match the Moving AI benchmarks&apos; optima.</source>
        <translation>8-fach verbundenes A* mit Oktil-Heuristik, ohne Eckenschneiden, auf einem neu abgetasteten Raster.
Hart, Nilsson und Raphael 1968; die Längen entsprechen den Optima der Moving-AI-Benchmarks.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>cells along the map&apos;s longer side (0 = one cell per pixel); a cell is blocked if any pixel in it is</source>
        <translation>Zellen entlang der längeren Kartenseite (0 = eine Zelle je Pixel); eine Zelle ist blockiert, wenn eines ihrer Pixel es ist</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>robot radius in metres: obstacles are grown by it before planning</source>
        <translation>Roboterradius in Metern: Hindernisse werden vor dem Planen um ihn vergrößert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Harmonic potential (Laplace on free space by SOR) and steepest descent: fluid flow.
Connolly, Burns and Weiss 1990; Kim and Khosla 1992.</source>
        <translation>Harmonisches Potential (Laplace auf dem freien Raum per SOR) und steilster Abstieg: Flüssigkeitsströmung.
Connolly, Burns und Weiss 1990; Kim und Khosla 1992.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>most SOR sweeps over the map</source>
        <translation>höchstens so viele SOR-Durchläufe über die Karte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stop when no pixel changes by more than this, relative to its value</source>
        <translation>anhalten, wenn sich kein Pixel um mehr als diesen Anteil seines Werts ändert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>over-relaxation factor (0 = the optimum for a square, 2 / (1 + sin(pi / n)))</source>
        <translation>Überrelaxationsfaktor (0 = das Optimum für ein Quadrat, 2 / (1 + sin(pi / n)))</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Standard artificial potential field: gradient descent on the Bulldozer field.
Khatib 1986; it stops with LocalMinimum where the field traps it.</source>
        <translation>Klassisches künstliches Potentialfeld: Gradientenabstieg auf dem Bulldozer-Feld.
Khatib 1986; hält mit LocalMinimum an, wo das Feld es fängt.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>length of one descent step in px</source>
        <translation>Länge eines Abstiegsschritts in px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>give up (LocalMinimum) after this many steps</source>
        <translation>nach so vielen Schritten aufgeben (LocalMinimum)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>trap test: steps over which the robot must move a quarter of what it stepped</source>
        <translation>Fallentest: Schritte, in denen sich der Roboter um ein Viertel seiner Schrittweite bewegen muss</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a: attraction per px of distance to the goal</source>
        <translation>a: Anziehung je px Abstand zum Ziel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>b: height of one obstacle cell&apos;s Gaussian bump</source>
        <translation>b: Höhe der Gauß-Beule einer Hinderniszelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sx = sy: width of the Gaussian bumps in px</source>
        <translation>sx = sy: Breite der Gauß-Beulen in px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive-gain APF: descent whose attractive/repulsive gains change at each trap.
Khatib 1986 with a gain-adaptation rule (see apf_planners.h); the paper&apos;s ref. [82].</source>
        <translation>APF mit adaptiver Verstärkung: Abstieg, dessen Anziehungs- und Abstoßungsverstärkung sich an jeder Falle ändert.
Khatib 1986 mit einer Anpassungsregel (siehe apf_planners.h); Referenz [82] des Papers.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>percent by which the gains change at each trap (kr up, ka down)</source>
        <translation>Prozent, um die sich die Verstärkungen an jeder Falle ändern (kr steigt, ka sinkt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>traps survived before giving up</source>
        <translation>überstandene Fallen vor dem Aufgeben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s probabilistic roadmap, stopped at its first exact solution.
Kavraki, Svestka, Latombe and Overmars 1996.</source>
        <translation>Probabilistische Roadmap von OMPL, angehalten bei ihrer ersten exakten Lösung.
Kavraki, Svestka, Latombe und Overmars 1996.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>roadmap milestones built before the query (grows on until solved)</source>
        <translation>Roadmap-Meilensteine, die vor der Anfrage gebaut werden (wächst bis zur Lösung weiter)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>seconds to keep growing the roadmap after the first solution (0 = stop at the first; &gt;0 is time-dependent)</source>
        <translation>Sekunden, die die Roadmap nach der ersten Lösung weiter wächst (0 = bei der ersten anhalten; &gt;0 ist zeitabhängig)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>give up (NoPath) after drawing this many random states</source>
        <translation>nach so vielen gezogenen Zufallszuständen aufgeben (NoPath)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>seed of every random generator</source>
        <translation>Startwert jedes Zufallsgenerators</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shorten the path by straight-line shortcuts</source>
        <translation>den Pfad durch geradlinige Abkürzungen verkürzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s rapidly-exploring random tree, stopped at its first exact solution.
LaValle 1998.</source>
        <translation>Rapidly-exploring Random Tree von OMPL, angehalten bei seiner ersten exakten Lösung.
LaValle 1998.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>longest tree edge in px (0 = OMPL&apos;s default, a fifth of the map&apos;s diagonal)</source>
        <translation>längste Baumkante in px (0 = OMPLs Standard, ein Fünftel der Kartendiagonale)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>probability of sampling the goal itself</source>
        <translation>Wahrscheinlichkeit, das Ziel selbst zu ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s asymptotically optimal RRT*, returning its best path after N iterations.
Karaman and Frazzoli 2011.</source>
        <translation>Asymptotisch optimales RRT* von OMPL, gibt nach N Iterationen seinen besten Pfad zurück.
Karaman und Frazzoli 2011.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>iterations before the best path is returned</source>
        <translation>Iterationen, bevor der beste Pfad zurückgegeben wird</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s bidirectional RRT-Connect, stopped at its first exact solution.
Kuffner and LaValle 2000.</source>
        <translation>Bidirektionales RRT-Connect von OMPL, angehalten bei seiner ersten exakten Lösung.
Kuffner und LaValle 2000.</translation>
    </message>
</context>
<context>
    <name>Prompter</name>
    <message>
        <location filename="../widgets/common/prompter.cpp" line="+13"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the changes to %1?</source>
        <translation>Änderungen an %1 speichern?</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>an unsaved map</source>
        <translation>einer ungespeicherten Karte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore Unsaved Work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bulldozer Studio did not close cleanly. Restore the work on %1 autosaved at %2?</source>
        <translation>Bulldozer Studio wurde nicht ordnungsgemäß beendet. Die um %2 automatisch gesicherte Arbeit an %1 wiederherstellen?</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Start the Robot Again</source>
        <translation>Roboter erneut starten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Resume</source>
        <translation>Wiederaufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re-plan From Here</source>
        <translation>Von hier neu planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From Waypoint 1</source>
        <translation>Ab Wegpunkt 1</translation>
    </message>
</context>
<context>
    <name>RobotFixes</name>
    <message>
        <location filename="../widgets/planning/robot_fixes.cpp" line="+38"/>
        <source>Robot: Point</source>
        <translation>Roboter: Punkt</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Smaller robot: radius %1 m</source>
        <translation>Kleinerer Roboter: Radius %1 m</translation>
    </message>
</context>
<context>
    <name>TraceCursor</name>
    <message>
        <location filename="../widgets/fieldview/trace_step_text.cpp" line="+32"/>
        <source>No local minimum: nothing to fill</source>
        <translation>Kein lokales Minimum: nichts aufzufüllen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step 0 of %1: before the fill</source>
        <translation>Schritt 0 von %1: vor dem Auffüllen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Step %1 of %2: block %3 (its part node %4) raised %5 -&gt; %6</source>
        <translation>Schritt %1 von %2: Block %3 (sein Teil, Knoten %4) angehoben: %5 -&gt; %6</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Step %1 of %2: block %3 raised %4 -&gt; %5</source>
        <translation>Schritt %1 von %2: Block %3 angehoben: %4 -&gt; %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The literal ramp cycles at iteration %1: block %2, raised at iteration %3 to %4, is a local minimum again (all its neighbours are higher), so the rule would raise it lower and lower for ever. The fill stops here; the default ramp does not cycle.</source>
        <translation>Die wörtliche Rampe gerät in Iteration %1 in einen Zyklus: Block %2, in Iteration %3 auf %4 angehoben, ist wieder ein lokales Minimum (alle Nachbarn liegen höher), also würde die Regel ihn immer tiefer und ohne Ende anheben. Das Auffüllen hält hier an; die Standardrampe gerät nie in einen Zyklus.</translation>
    </message>
</context>
<context>
    <name>Undo Commands</name>
    <message>
        <location filename="../widgets/document/change_parameter.cpp" line="+25"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Change Planner to %1</source>
        <translation>Planer zu %1 wechseln</translation>
    </message>
    <message>
        <location filename="../widgets/document/clear_map.cpp" line="+21"/>
        <source>Clear Map</source>
        <translation>Karte leeren</translation>
    </message>
    <message>
        <location filename="../widgets/document/move_marker.cpp" line="+14"/>
        <source>Move Goal</source>
        <translation>Ziel verschieben</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Move Start</source>
        <translation>Start verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/document/new_map.cpp" line="+16"/>
        <source>New Map %1 x %2</source>
        <translation>Neue Karte %1 x %2</translation>
    </message>
    <message>
        <location filename="../widgets/document/resize_map.cpp" line="+31"/>
        <source>Resize Map to %1 x %2</source>
        <translation>Kartengröße auf %1 x %2 ändern</translation>
    </message>
    <message>
        <location filename="../widgets/document/map_document.cpp" line="+124"/>
        <source>Change Robot to %1</source>
        <translation>Roboter zu %1 ändern</translation>
    </message>
    <message>
        <location filename="../widgets/document/set_datum.cpp" line="+13"/>
        <source>Set Geodetic Datum</source>
        <translation>Geodätisches Datum festlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove Geodetic Datum</source>
        <translation>Geodätisches Datum entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/document/paint_cells.cpp" line="+14"/>
        <source>Brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eraser</source>
        <translation>Radierer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line</source>
        <translation>Linie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rectangle</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ellipse</source>
        <translation>Ellipse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon</source>
        <translation>Polygon</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bucket Fill</source>
        <translation>Füllwerkzeug</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Eraser (draw)</source>
        <translation>Radierer (zeichnen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (erase)</source>
        <translation>%1 (radieren)</translation>
    </message>
</context>
<context>
    <name>ViewExport</name>
    <message>
        <location filename="../widgets/fieldview/view_export.cpp" line="+17"/>
        <source>Export View</source>
        <translation>Ansicht exportieren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot Export View</source>
        <translation>Ansicht kann nicht exportiert werden</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export View...</source>
        <translation>Ansicht exportieren...</translation>
    </message>
</context>
<context>
    <name>bd::AboutDialog</name>
    <message>
        <location filename="../widgets/mainwindow/about_dialog.cpp" line="+86"/>
        <source>About Bulldozer Studio</source>
        <translation>Über Bulldozer Studio</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Draw and edit maps, place start and goal, plan paths for a mobile robot with the Bulldozer technique, compare it with the baselines, follow the path with a tracking controller and send it to a robot.</source>
        <translation>Karten zeichnen und bearbeiten, Start und Ziel setzen, Pfade für einen mobilen Roboter mit der Bulldozer-Technik planen, sie mit den Vergleichsverfahren vergleichen, dem Pfad mit einem Bahnfolgeregler folgen und ihn an einen Roboter senden.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The paper it implements:</source>
        <translation>Das Paper, das es umsetzt:</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+9"/>
        <source>Licence</source>
        <translation>Lizenz</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Bulldozer Studio&apos;s own source code is under the MIT licence. The application as built links QCustomPlot and Qt Data Visualization, which are under the GPL version 3, so the application as a whole is distributed under the terms of the GPL version 3 or later.</source>
        <translation>Der eigene Quellcode von Bulldozer Studio steht unter der MIT-Lizenz. Die gebaute Anwendung bindet QCustomPlot und Qt Data Visualization ein, die unter der GPL Version 3 stehen; die Anwendung als Ganzes wird daher unter den Bedingungen der GPL Version 3 oder später verbreitet.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Libraries</source>
        <translation>Bibliotheken</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Qt version at run time: %1</source>
        <translation>Qt-Version zur Laufzeit: %1</translation>
    </message>
</context>
<context>
    <name>bd::AnimationDialog</name>
    <message>
        <location filename="../widgets/fieldview/animation_dialog.cpp" line="+26"/>
        <location line="+82"/>
        <location line="+15"/>
        <location line="+12"/>
        <source>Export Animation</source>
        <translation>Animation exportieren</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Blocks</source>
        <translation>Blöcke</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Field 2-D</source>
        <translation>Feld 2-D</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Field 3-D</source>
        <translation>Feld 3-D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path construction</source>
        <translation>Pfadaufbau</translation>
    </message>
    <message>
        <location line="+18"/>
        <source> frames/s</source>
        <translation> Bilder/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Animated GIF (.gif)</source>
        <translation>Animiertes GIF (.gif)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MP4 video (.mp4)</source>
        <translation>MP4-Video (.mp4)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>View:</source>
        <translation>Ansicht:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From step:</source>
        <translation>Von Schritt:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To step:</source>
        <translation>Bis Schritt:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame rate:</source>
        <translation>Bildrate:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export...</source>
        <translation>Exportieren...</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 frames, one per step with its caption: %2 s at %3 frames/s.</source>
        <translation>%1 Bilder, eines pro Schritt mit seiner Beschriftung: %2 s bei %3 Bildern/s.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Plan a map with the Bulldozer planner first: the animation shows its fill step by step.</source>
        <translation>Planen Sie zuerst eine Karte mit dem Bulldozer-Planer: die Animation zeigt seine Füllung Schritt für Schritt.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Animated GIF (*.gif)</source>
        <translation>Animiertes GIF (*.gif)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MP4 video (*.mp4)</source>
        <translation>MP4-Video (*.mp4)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Writing %1...</source>
        <translation>%1 wird geschrieben...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cannot Export Animation</source>
        <translation>Animation kann nicht exportiert werden</translation>
    </message>
</context>
<context>
    <name>bd::BlockSearchView</name>
    <message>
        <location filename="../widgets/fieldview/block_search_view.cpp" line="+97"/>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>round</source>
        <translation>Runde</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>best potential</source>
        <translation>bestes Potential</translation>
    </message>
</context>
<context>
    <name>bd::BlockView</name>
    <message>
        <location filename="../widgets/fieldview/block_view.cpp" line="+152"/>
        <source>1 step</source>
        <translation>1 Schritt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 steps</source>
        <translation>%1 Schritten</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Steepest descent from block %1: trapped in block %2 after %3</source>
        <translation>Steilster Abstieg von Block %1: in Block %2 gefangen nach %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steepest descent from block %1: reaches the goal&apos;s block %2 in %3</source>
        <translation>Steilster Abstieg von Block %1: erreicht den Zielblock %2 in %3</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Blocks</source>
        <translation>Blöcke</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Block %1, part %2: %3</source>
        <translation>Block %1, Teil %2: %3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, part of %2 (%3)</source>
        <translation>%1, Teil von %2 (%3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> impassable</source>
        <translation> unpassierbar</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No neighbours.</source>
        <translation>Keine Nachbarn.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neighbours: %1.</source>
        <translation>Nachbarn: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not a local minimum: it is the goal&apos;s block.</source>
        <translation>Kein lokales Minimum: Es ist der Zielblock.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not a local minimum: it is impassable.</source>
        <translation>Kein lokales Minimum: Er ist unpassierbar.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not a local minimum: neighbour %1 is lower (%2 &lt; %3).</source>
        <translation>Kein lokales Minimum: Nachbar %1 liegt tiefer (%2 &lt; %3).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A local minimum: it has no enterable neighbour.</source>
        <translation>Ein lokales Minimum: Er hat keinen betretbaren Nachbarn.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>A local minimum: none of its %n enterable neighbour(s) is lower.</source>
        <translation>
            <numerusform>Ein lokales Minimum: Keiner seiner %n betretbaren Nachbarn liegt tiefer.</numerusform>
            <numerusform>Ein lokales Minimum: Keiner seiner %n betretbaren Nachbarn liegt tiefer.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Raised at this step.</source>
        <translation>In diesem Schritt angehoben.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No blocks yet: plan a map to see them.</source>
        <translation>Noch keine Blöcke: Planen Sie eine Karte, um sie zu sehen.</translation>
    </message>
    <message>
        <location line="+168"/>
        <source>id</source>
        <translation>ID</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>local minimum</source>
        <translation>lokales Minimum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the goal&apos;s block</source>
        <translation>der Block des Ziels</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>raised at this step</source>
        <translation>in diesem Schritt angehoben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the descent&apos;s next block</source>
        <translation>der nächste Block des Abstiegs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>its neighbours</source>
        <translation>seine Nachbarn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>impassable</source>
        <translation>unpassierbar</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no route to the goal</source>
        <translation>kein Weg zum Ziel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>steepest block descent</source>
        <translation>steilster Blockabstieg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>planned path</source>
        <translation>geplanter Pfad</translation>
    </message>
    <message>
        <location line="+123"/>
        <source>Block %1 is cut by a wall into %2 parts: %3</source>
        <translation>Block %1 wird von einer Wand in %2 Teile geteilt: %3</translation>
    </message>
    <message>
        <location line="-388"/>
        <source>Block %1: %2</source>
        <translation>Block %1: %2</translation>
    </message>
    <message>
        <location line="+386"/>
        <source>node %1: %2</source>
        <translation>Knoten %1: %2</translation>
    </message>
</context>
<context>
    <name>bd::BrushTool</name>
    <message>
        <location filename="../widgets/tools/brush_tool.h" line="+17"/>
        <source>Brush</source>
        <translation>Pinsel</translation>
    </message>
</context>
<context>
    <name>bd::BucketFillTool</name>
    <message>
        <location filename="../widgets/tools/bucket_fill_tool.h" line="+15"/>
        <source>Bucket Fill</source>
        <translation>Füllwerkzeug</translation>
    </message>
</context>
<context>
    <name>bd::CanvasToolTips</name>
    <message>
        <location filename="../widgets/mainwindow/canvas_tooltips.cpp" line="+35"/>
        <source>Start (S): drag it with any tool to move it</source>
        <translation>Start (S): mit jedem Werkzeug ziehen, um ihn zu verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Goal (G): drag it with any tool to move it</source>
        <translation>Ziel (G): mit jedem Werkzeug ziehen, um es zu verschieben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot, where it last reported itself; the orange line is the trail it drove</source>
        <translation>Der Roboter, wo er sich zuletzt gemeldet hat; die orange Linie ist die Spur, die er gefahren ist</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Block point: the point the optimizer chose inside its block for the path to pass through. The shortcuts and the taut path may leave it off the final path.</source>
        <translation>Blockpunkt: der Punkt, den der Optimierer in seinem Block für den Pfad gewählt hat. Die Abkürzungen und der gespannte Pfad können ihn im endgültigen Pfad auslassen.</translation>
    </message>
</context>
<context>
    <name>bd::CompareChart</name>
    <message>
        <location filename="../widgets/compare/compare_chart.cpp" line="+114"/>
        <source>Path length</source>
        <translation>Pfadlänge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length (px)</source>
        <translation>Länge (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning time</source>
        <translation>Planungszeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time (ms, log scale)</source>
        <translation>Zeit (ms, logarithmische Skala)</translation>
    </message>
</context>
<context>
    <name>bd::CompareDock</name>
    <message>
        <location filename="../widgets/compare/compare_dock.cpp" line="+14"/>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
</context>
<context>
    <name>bd::ComparePanel</name>
    <message>
        <location filename="../widgets/compare/compare_panel.cpp" line="+98"/>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan with every ticked planner on the current map, start and goal</source>
        <translation>Mit jedem angehakten Planer auf der aktuellen Karte, mit aktuellem Start und Ziel planen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export table...</source>
        <translation>Tabelle exportieren...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export figure...</source>
        <translation>Abbildung exportieren...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Timed runs:</source>
        <translation>Gemessene Läufe:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Each planner runs once to warm up, then this many times; the table shows the median time and the range</source>
        <translation>Jeder Planer läuft einmal zum Aufwärmen, dann so oft; die Tabelle zeigt den Median der Zeit und die Spanne</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The planners to compare; Bulldozer with the Parameters panel&apos;s values, the others with their defaults, all with fixed seeds</source>
        <translation>Die zu vergleichenden Planer; Bulldozer mit den Werten aus dem Parameter-Bereich, die anderen mit ihren Standardwerten, alle mit festen Startwerten</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>There is no map to plan on: open a map or make a new one first.</source>
        <translation>Es gibt keine Karte zum Planen: Öffnen Sie zuerst eine Karte oder erstellen Sie eine neue.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The start is outside the map or on an obstacle: drag S to a free pixel.</source>
        <translation>Der Start liegt außerhalb der Karte oder auf einem Hindernis: Ziehen Sie S auf ein freies Pixel.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The goal is outside the map or on an obstacle: drag G to a free pixel.</source>
        <translation>Das Ziel liegt außerhalb der Karte oder auf einem Hindernis: Ziehen Sie G auf ein freies Pixel.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No planner is ticked: tick at least one planner to compare.</source>
        <translation>Kein Planer ist angehakt: Haken Sie mindestens einen Planer zum Vergleichen an.</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1 of %2: %3</source>
        <translation>%1 von %2: %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning with %1...</source>
        <translation>Planung mit %1...</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled after %1 of %2 planners.</source>
        <translation>Abgebrochen nach %1 von %2 Planern.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2 planners found a path.</source>
        <translation>%1 von %2 Planern haben einen Pfad gefunden.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The map, start, goal or robot changed: the comparison is greyed until you Run again.</source>
        <translation>Karte, Start, Ziel oder Roboter wurden geändert: Der Vergleich bleibt ausgegraut, bis Sie erneut auf „Starten“ klicken.</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Cannot export %1: %2</source>
        <translation>%1 kann nicht exportiert werden: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export Comparison Table</source>
        <translation>Vergleichstabelle exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV table (*.csv)</source>
        <translation>CSV-Tabelle (*.csv)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export Comparison Figure</source>
        <translation>Vergleichsabbildung exportieren</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Compare planners</source>
        <translation>Planer vergleichen</translation>
    </message>
</context>
<context>
    <name>bd::CompareTableModel</name>
    <message>
        <location filename="../widgets/compare/compare_table_model.cpp" line="+39"/>
        <source>Out of date: the map, start, goal or robot changed since; run again</source>
        <translation>Veraltet: Karte, Start, Ziel oder Roboter haben sich seitdem geändert; erneut starten</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Path length in map pixels, as the paper&apos;s tables give it</source>
        <translation>Pfadlänge in Kartenpixeln, wie in den Tabellen des Papers angegeben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Planning time as the planner reported it (Result::totalMs): the median of the timed runs, each planner run once before them to warm up</source>
        <translation>Planungszeit, wie vom Planer gemeldet (Result::totalMs): der Median der gemessenen Läufe, vor denen jeder Planer einmal zum Aufwärmen lief</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The fastest and the slowest of the timed runs</source>
        <translation>Der schnellste und der langsamste der gemessenen Läufe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The least distance from the path to an obstacle, on the map as drawn</source>
        <translation>Der kleinste Abstand des Pfads zu einem Hindernis, auf der Karte wie gezeichnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Waypoints where the heading changes</source>
        <translation>Wegpunkte, an denen sich der Kurs ändert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading change per metre travelled, in radians: lower is smoother</source>
        <translation>Kursänderung je gefahrenem Meter, in Radiant: niedriger ist glatter</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length (px)</source>
        <translation>Länge (px)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time (ms)</source>
        <translation>Zeit (ms)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Range (ms)</source>
        <translation>Spanne (ms)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clearance (m)</source>
        <translation>Abstand (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turns</source>
        <translation>Richtungswechsel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Smoothness (rad/m)</source>
        <translation>Glattheit (rad/m)</translation>
    </message>
</context>
<context>
    <name>bd::CompareViews</name>
    <message>
        <location filename="../widgets/compare/compare_views.cpp" line="+30"/>
        <source>Table</source>
        <translation>Tabelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chart</source>
        <translation>Diagramm</translation>
    </message>
</context>
<context>
    <name>bd::EllipseTool</name>
    <message>
        <location filename="../widgets/tools/ellipse_tool.h" line="+15"/>
        <source>Ellipse</source>
        <translation>Ellipse</translation>
    </message>
</context>
<context>
    <name>bd::EraserTool</name>
    <message>
        <location filename="../widgets/tools/eraser_tool.h" line="+15"/>
        <source>Eraser</source>
        <translation>Radierer</translation>
    </message>
</context>
<context>
    <name>bd::FieldView2D</name>
    <message>
        <location filename="../widgets/fieldview/field_view_2d.cpp" line="+123"/>
        <source>Pixel potential</source>
        <translation>Potential je Pixel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block values at this step</source>
        <translation>Blockwerte in diesem Schritt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pixel potential: the potential at every pixel, before any fill.
Block values at this step: each block&apos;s value at the stepper&apos;s step (its mean before the fill, raised as the fill goes on), as the planner sees them.</source>
        <translation>Potential je Pixel: das Potential an jedem Pixel, vor jeder Füllung.
Blockwerte in diesem Schritt: der Wert jedes Blocks im Schritt des Schrittreglers (sein Mittelwert vor der Füllung, angehoben, während die Füllung fortschreitet), wie der Planer sie sieht.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clipped (95 %)</source>
        <translation>Abgeschnitten (95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Logarithmic</source>
        <translation>Logarithmisch</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The ridges around obstacles are far higher than the bowl at the goal; clipping or a logarithmic scale keeps the bowl visible.</source>
        <translation>Die Grate um Hindernisse sind weit höher als die Mulde am Ziel; Abschneiden oder eine logarithmische Skala hält die Mulde sichtbar.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Block grid</source>
        <translation>Blockraster</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+318"/>
        <location line="+86"/>
        <source>potential</source>
        <translation>Potential</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>(%1, %2)  block %3  %4</source>
        <translation>(%1, %2)  Block %3  %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>(%1, %2)  %3</source>
        <translation>(%1, %2)  %3</translation>
    </message>
    <message>
        <location line="+213"/>
        <source>Field 2-D</source>
        <translation>Feld 2-D</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>block value</source>
        <translation>Blockwert</translation>
    </message>
</context>
<context>
    <name>bd::FieldView3D</name>
    <message>
        <location filename="../widgets/fieldview/field_view_3d.cpp" line="+115"/>
        <source>Raw potential</source>
        <translation>Rohes Potential</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block averages</source>
        <translation>Blockmittelwerte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block values at this step</source>
        <translation>Blockwerte in diesem Schritt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Raw: the potential at every pixel.
Block averages: each block&apos;s mean before the fill.
Block values at this step: the block values at the stepper&apos;s step, as the planner sees them.</source>
        <translation>Roh: das Potential an jedem Pixel.
Blockmittel: der Mittelwert jedes Blocks vor der Füllung.
Blockwerte in diesem Schritt: die Blockwerte im Schritt des Schrittreglers, wie der Planer sie sieht.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clipped (95 %)</source>
        <translation>Abgeschnitten (95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Logarithmic</source>
        <translation>Logarithmisch</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clamp the heights: the bumps on the obstacles dwarf the bowl around the goal.</source>
        <translation>Die Höhen begrenzen: Die Beulen auf den Hindernissen lassen die Mulde um das Ziel winzig erscheinen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+151"/>
        <source>Clamp %1 %</source>
        <translation>Begrenzung %1 %</translation>
    </message>
    <message>
        <location line="-149"/>
        <source>The 3-D view appears when this panel is shown.</source>
        <translation>Die 3-D-Ansicht erscheint, sobald dieser Bereich angezeigt wird.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The 3-D view needs an OpenGL window; the &quot;%1&quot; platform has none. The 2-D view shows the same field.</source>
        <translation>Die 3-D-Ansicht benötigt ein OpenGL-Fenster; die Plattform „%1“ bietet keines. Die 2-D-Ansicht zeigt dasselbe Feld.</translation>
    </message>
    <message>
        <location line="+199"/>
        <source>The 3-D view has nothing to export without OpenGL (the &quot;%1&quot; platform).</source>
        <translation>Die 3-D-Ansicht hat ohne OpenGL nichts zu exportieren (Plattform „%1“).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The 3-D view could not be rendered.</source>
        <translation>Die 3-D-Ansicht konnte nicht gerendert werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Field 3-D</source>
        <translation>Feld 3-D</translation>
    </message>
    <message>
        <location line="+150"/>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>log10 value</source>
        <translation>log10-Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>block value</source>
        <translation>Blockwert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>potential</source>
        <translation>Potential</translation>
    </message>
</context>
<context>
    <name>bd::FillExplorer</name>
    <message>
        <location filename="../widgets/fieldview/fill_explorer.cpp" line="+74"/>
        <source>Blocks</source>
        <translation>Blöcke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field 2-D</source>
        <translation>Feld 2-D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field 3-D</source>
        <translation>Feld 3-D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path construction</source>
        <translation>Pfadaufbau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After the fill: the search for a point inside each block (the pack and its convergence), the Dijkstra detours and the shortcuts</source>
        <translation>Nach dem Auffüllen: die Suche nach einem Punkt in jedem Block (das Rudel und seine Konvergenz), die Dijkstra-Umwege und die Abkürzungen</translation>
    </message>
</context>
<context>
    <name>bd::FillExplorerDock</name>
    <message>
        <location filename="../widgets/fieldview/fill_explorer_dock.cpp" line="+11"/>
        <source>Fill</source>
        <translation>Auffüllen</translation>
    </message>
</context>
<context>
    <name>bd::FillStepper</name>
    <message>
        <location filename="../widgets/fieldview/fill_stepper.cpp" line="+37"/>
        <source>First step: before the fill</source>
        <translation>Erster Schritt: vor dem Auffüllen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step back</source>
        <translation>Schritt zurück</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step forward</source>
        <translation>Schritt vorwärts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last step: the filled field, or the finished path</source>
        <translation>Letzter Schritt: das aufgefüllte Feld oder der fertige Pfad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous phase</source>
        <translation>Vorige Phase</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Next phase: the filled field, the descent, the search in the blocks, the detours, the shortcuts</source>
        <translation>Nächste Phase: das aufgefüllte Feld, der Abstieg, die Suche in den Blöcken, die Umwege, die Abkürzungen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The step: 0 is the field before the fill; the fill&apos;s steps come first, then the path&apos;s construction (descent, the search in each block, detours, shortcuts).
Keys, wherever the focus is in this panel: Left / Right a step, Home / End the first / last, Page Up / Page Down the previous / next phase, Ctrl+Left / Ctrl+Right the previous / next block (past a search&apos;s rounds).</source>
        <translation>Der Schritt: 0 ist das Feld vor der Füllung; zuerst kommen die Schritte der Füllung, dann der Aufbau des Pfads (Abstieg, die Suche in jedem Block, Umwege, Abkürzungen).
Tasten, wo immer der Fokus in diesem Bereich liegt: Links / Rechts ein Schritt, Pos1 / Ende der erste / letzte, Bild auf / Bild ab die vorige / nächste Phase, Strg+Links / Strg+Rechts der vorige / nächste Block (über die Runden einer Suche hinweg).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>How fast Play walks through the steps</source>
        <translation>Wie schnell „Abspielen“ die Schritte durchläuft</translation>
    </message>
    <message>
        <location line="+217"/>
        <source>Path step %1 of %2: %3</source>
        <translation>Pfadschritt %1 von %2: %3</translation>
    </message>
    <message>
        <location line="-218"/>
        <source> steps/s</source>
        <translation> Schritte/s</translation>
    </message>
</context>
<context>
    <name>bd::LineTool</name>
    <message>
        <location filename="../widgets/tools/line_tool.h" line="+15"/>
        <source>Line</source>
        <translation>Linie</translation>
    </message>
</context>
<context>
    <name>bd::MainWindow</name>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+194"/>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="+67"/>
        <source>Planning...</source>
        <translation>Planung läuft...</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_menus.cpp" line="+68"/>
        <location line="+125"/>
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <location line="-122"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Live Mode</source>
        <translation>&amp;Live-Modus</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Plan a path from the start to the goal</source>
        <translation>Einen Pfad vom Start zum Ziel planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the plan being made</source>
        <translation>Die laufende Planung abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Re-plan while you drag the markers or draw</source>
        <translation>Neu planen, während Sie die Markierungen ziehen oder zeichnen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;New Map...</source>
        <translation>&amp;Neue Karte...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open...</source>
        <translation>&amp;Öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Default Map</source>
        <translation>S&amp;tandardkarte öffnen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Save &amp;As...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export &amp;Path...</source>
        <translation>&amp;Pfad exportieren...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export &amp;Image...</source>
        <translation>B&amp;ild exportieren...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Show the map&apos;s pixels as a grid when zoomed in</source>
        <translation>Die Pixel der Karte beim Vergrößern als Gitter zeigen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Show the planner&apos;s blocks: the grid the field is averaged over</source>
        <translation>Die Blöcke des Planers zeigen: das Gitter, über das das Feld gemittelt wird</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="-128"/>
        <source>Re&amp;size Map...</source>
        <translation>Karten&amp;größe ändern...</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="-34"/>
        <source>Maps larger than %1 x %1 re-plan when you release the mouse; press F5 to plan.</source>
        <translation>Karten größer als %1 x %1 werden beim Loslassen der Maus neu geplant; F5 plant.</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_menus.cpp" line="-29"/>
        <source>Open &amp;Example</source>
        <translation>&amp;Beispiel öffnen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Export &amp;View...</source>
        <translation>&amp;Ansicht exportieren...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export &amp;Animation...</source>
        <translation>&amp;Animation exportieren...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Clear Map</source>
        <translation>Karte &amp;leeren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Geodetic &amp;Datum...</source>
        <translation>Geodätisches &amp;Datum...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smaller Brush</source>
        <translation>Kleinerer Pinsel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Larger Brush</source>
        <translation>Größerer Pinsel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;In</source>
        <translation>&amp;Vergrößern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit to Window</source>
        <translation>&amp;An Fenster anpassen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Actual Size (1:1)</source>
        <translation>&amp;Originalgröße (1:1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Pixel Grid</source>
        <translation>&amp;Pixelraster</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Block Grid</source>
        <translation>&amp;Blockraster</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Main</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;About Bulldozer Studio</source>
        <translation>Ü&amp;ber Bulldozer Studio</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_status.cpp" line="+89"/>
        <source>Zoom %L1%</source>
        <translation>Zoom %L1%</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+11"/>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tracking</source>
        <translation>Bahnverfolgung</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_status.cpp" line="-34"/>
        <source>px (%L1, %L2)  world (%L3, %L4) m</source>
        <translation>px (%L1, %L2)  Welt (%L3, %L4) m</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+6"/>
        <source>block %L1</source>
        <translation>Block %L1</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>block %L1 (part node %L2)</source>
        <translation>Block %L1 (Teilknoten %L2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> value %L1 (filled %L2)</source>
        <translation> Wert %L1 (aufgefüllt %L2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> value %L1</source>
        <translation> Wert %L1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>  potential %L1</source>
        <translation>  Potential %L1</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>outside the map</source>
        <translation>außerhalb der Karte</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="+6"/>
        <source>Re-plans take %1 ms: live mode now re-plans when you release the mouse (Ctrl+L turns it back on).</source>
        <translation>Neuplanungen dauern %1 ms: der Live-Modus plant jetzt beim Loslassen der Maus neu (Strg+L schaltet ihn wieder ein).</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+84"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_files.cpp" line="+67"/>
        <source>Still opening %1; try again when it is shown.</source>
        <translation>%1 wird noch geöffnet; versuchen Sie es erneut, sobald es angezeigt wird.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Opening %1...</source>
        <translation>%1 wird geöffnet...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot Open Map</source>
        <translation>Karte kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot open %1:
%2</source>
        <translation>%1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opened %1; its robot &quot;%2&quot; is not a known robot: the robot in use is kept.</source>
        <translation>%1 geöffnet; sein Roboter „%2“ ist kein bekannter Roboter: der verwendete Roboter bleibt.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cannot Plan on This Map Yet</source>
        <translation>Auf dieser Karte kann noch nicht geplant werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2
Move the start (S) or the goal (G) to a free place to plan.</source>
        <translation>%1: %2
Verschieben Sie den Start (S) oder das Ziel (G) an einen freien Ort, um zu planen.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The default map maps/map4.yaml was not found; showing an empty map.</source>
        <translation>Die Standardkarte maps/map4.yaml wurde nicht gefunden; eine leere Karte wird angezeigt.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot Save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cannot save %1:
%2
The previous file, if any, is unchanged.</source>
        <translation>%1 kann nicht gespeichert werden:
%2
Eine eventuell vorhandene frühere Datei bleibt unverändert.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Save Scenario</source>
        <translation>Szenario speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scenario (*.yaml)</source>
        <translation>Szenario (*.yaml)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open Map</source>
        <translation>Karte öffnen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the new map</source>
        <translation>der neuen Karte</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+6"/>
        <source>Cannot Export Path</source>
        <translation>Pfad kann nicht exportiert werden</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>There is no planned path to export to %1.</source>
        <translation>Es gibt keinen geplanten Pfad, der nach %1 exportiert werden kann.</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+11"/>
        <source>Cannot write %1:
%2</source>
        <translation>%1 kann nicht geschrieben werden:
%2</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Exported the path to %1</source>
        <translation>Pfad nach %1 exportiert</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot Export Image</source>
        <translation>Bild kann nicht exportiert werden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported the image to %1</source>
        <translation>Bild nach %1 exportiert</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export Path</source>
        <translation>Pfad exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV, pixels (*.csv);;nav_msgs/Path JSON (*.json);;nav_msgs/Path YAML (*.yaml);;QGroundControl plan (*.plan);;Mission Planner waypoints (*.waypoints)</source>
        <translation>CSV, Pixel (*.csv);;nav_msgs/Path JSON (*.json);;nav_msgs/Path YAML (*.yaml);;QGroundControl-Plan (*.plan);;Mission-Planner-Wegpunkte (*.waypoints)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Export Image</source>
        <translation>Bild exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>New Map</source>
        <translation>Neue Karte</translation>
    </message>
    <message>
        <location line="+12"/>
        <source> m/px</source>
        <translation> m/px</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+24"/>
        <source>Width (px)</source>
        <translation>Breite (px)</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+24"/>
        <source>Height (px)</source>
        <translation>Höhe (px)</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Resolution</source>
        <translation>Auflösung</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Resize Map</source>
        <translation>Kartengröße ändern</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Geodetic Datum</source>
        <translation>Geodätisches Datum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The map has no place on the Earth</source>
        <translation>Die Karte hat keinen Ort auf der Erde</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The compass bearing of the map&apos;s up (+y) axis, clockwise from true north</source>
        <translation>Die Kompassrichtung der Aufwärtsachse (+y) der Karte, im Uhrzeigersinn ab geografisch Nord</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Latitude of the world origin</source>
        <translation>Breitengrad des Weltursprungs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longitude of the world origin</source>
        <translation>Längengrad des Weltursprungs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heading of the map&apos;s up axis</source>
        <translation>Kurs der Aufwärtsachse der Karte</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>New size</source>
        <translation>Neue Größe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Map Too Large</source>
        <translation>Karte zu groß</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Clear Recent Files</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_recovery.cpp" line="+50"/>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Cannot Restore</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot restore %1:
%2</source>
        <translation>%1 kann nicht wiederhergestellt werden:
%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Restored the autosaved work; save it to keep it.</source>
        <translation>Die automatisch gesicherte Arbeit wurde wiederhergestellt; speichern Sie sie, um sie zu behalten.</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_robot.cpp" line="+43"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+98"/>
        <source>The path was planned for a point robot; a real robot needs its footprint (Parameters &gt; Robot). Send anyway?</source>
        <translation>Der Pfad wurde für einen Punktroboter geplant; ein echter Roboter braucht seine Grundfläche (Parameter &gt; Roboter). Trotzdem senden?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The robot (%1) covers a circle of radius %2 m, but the path was planned for a robot radius of %3 m: it may lead the robot closer to obstacles than it fits. Plan again (F5) or send the path anyway?</source>
        <translation>Der Roboter (%1) bedeckt einen Kreis mit Radius %2 m, der Pfad wurde aber für einen Roboterradius von %3 m geplant: Er kann den Roboter näher an Hindernisse führen, als er passt. Neu planen (F5) oder den Pfad trotzdem senden?</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Not sent: there is no planned path. Plan one first (F5).</source>
        <translation>Nicht gesendet: Es gibt keinen geplanten Pfad. Zuerst planen (F5).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not sent: no robot online. Connect first.</source>
        <translation>Nicht gesendet: Kein Roboter online. Zuerst verbinden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Check the Robot&apos;s Footprint</source>
        <translation>Grundfläche des Roboters prüfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not sent: the path was not planned for the robot&apos;s footprint.</source>
        <translation>Nicht gesendet: Der Pfad wurde nicht für die Grundfläche des Roboters geplant.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Not sent: %1 takes latitude / longitude waypoints, and this map has no geodetic datum. Give the map its place on the Earth (Edit &gt; Geodetic Datum...) first.</source>
        <translation>Nicht gesendet: %1 erwartet Wegpunkte in Breite / Länge, und diese Karte hat kein geodätisches Datum. Geben Sie der Karte zuerst ihren Ort auf der Erde (Bearbeiten &gt; Geodätisches Datum...).</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Start cancelled: the robot stays where it is.</source>
        <translation>Start abgebrochen: Der Roboter bleibt, wo er ist.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not re-planned: the robot has not reported where it is.</source>
        <translation>Nicht neu geplant: Der Roboter hat nicht gemeldet, wo er ist.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not re-planned: the robot stands outside the map.</source>
        <translation>Nicht neu geplant: Der Roboter steht außerhalb der Karte.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-planning from the robot&apos;s position (%1, %2)</source>
        <translation>Neuplanung ab der Position des Roboters (%1, %2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Re-planning from the robot&apos;s position failed: the robot stays.</source>
        <translation>Neuplanung ab der Position des Roboters fehlgeschlagen: Der Roboter bleibt stehen.</translation>
    </message>
    <message>
        <location line="-69"/>
        <source>Send Anyway</source>
        <translation>Trotzdem senden</translation>
    </message>
</context>
<context>
    <name>bd::MapCanvas</name>
    <message>
        <location filename="../widgets/canvas/map_canvas_painting.cpp" line="+240"/>
        <source>Plan cancelled</source>
        <translation>Planung abgebrochen</translation>
    </message>
</context>
<context>
    <name>bd::MarkerTool</name>
    <message>
        <location filename="../widgets/tools/marker_tool.h" line="+16"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
</context>
<context>
    <name>bd::ParametersPanel</name>
    <message>
        <location filename="../widgets/panels/parameters_panel.cpp" line="+73"/>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Point (the paper)</source>
        <translation>Punkt (wie im Paper)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pioneer 3-DX</source>
        <translation>Pioneer 3-DX</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Custom</source>
        <translation>Eigener</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The robot the path is planned and tracked for: its radius and the clearance kept beyond it (Custom: set robot-radius and clearance)</source>
        <translation>Der Roboter, für den der Pfad geplant und verfolgt wird: sein Radius und der Abstand darüber hinaus (Eigener: robot-radius und clearance einstellen)</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Reset to Defaults</source>
        <translation>Auf Standardwerte zurücksetzen</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>No planner is available.</source>
        <translation>Kein Planer verfügbar.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This planner has no parameters.</source>
        <translation>Dieser Planer hat keine Parameter.</translation>
    </message>
</context>
<context>
    <name>bd::PlanProgressBar</name>
    <message>
        <location filename="../widgets/planning/plan_progress_bar.cpp" line="+29"/>
        <source>Planning...</source>
        <translation>Planung läuft...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1/%2 %3</source>
        <translation>%1/%2 %3</translation>
    </message>
</context>
<context>
    <name>bd::PolygonTool</name>
    <message>
        <location filename="../widgets/tools/polygon_tool.h" line="+20"/>
        <source>Polygon</source>
        <translation>Polygon</translation>
    </message>
</context>
<context>
    <name>bd::RectangleTool</name>
    <message>
        <location filename="../widgets/tools/rectangle_tool.h" line="+15"/>
        <source>Rectangle</source>
        <translation>Rechteck</translation>
    </message>
</context>
<context>
    <name>bd::RobotPanel</name>
    <message>
        <location filename="../widgets/robot/robot_panel.cpp" line="+63"/>
        <source>Emergency Stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the robot&apos;s wheels at once (Ctrl+Space or Pause): MAV_CMD_COMPONENT_ARM_DISARM, forced</source>
        <translation>Die Räder des Roboters sofort anhalten (Strg+Leertaste oder Pause): MAV_CMD_COMPONENT_ARM_DISARM, erzwungen</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location line="+84"/>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial</source>
        <translation>Seriell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>UDP</source>
        <translation>UDP</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Look for serial ports again</source>
        <translation>Erneut nach seriellen Schnittstellen suchen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>host:port this workstation listens on; the robot sends to it</source>
        <translation>host:port, an dem dieser Rechner lauscht; der Roboter sendet dorthin</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>The document&apos;s robot (Parameters &gt; Robot): the path is planned for its footprint and checked against it before it is sent</source>
        <translation>Der Roboter des Dokuments (Parameter &gt; Roboter): Der Pfad wird für seine Grundfläche geplant und vor dem Senden damit verglichen</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>Signing key</source>
        <translation>Signaturschlüssel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none (unsigned)</source>
        <translation>keiner (unsigniert)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A MAVLink 2 signing key file (bulldozer key new FILE): the link is signed with it and only frames signed with it are accepted</source>
        <translation>Eine MAVLink-2-Schlüsseldatei (bulldozer key new DATEI): die Verbindung wird damit signiert, und nur damit signierte Rahmen werden angenommen</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+42"/>
        <source>Choose the signing key file</source>
        <translation>Die Schlüsseldatei wählen</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>Change...</source>
        <translation>Ändern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Choose the robot in the Parameters panel</source>
        <translation>Den Roboter im Parameter-Bereich wählen</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heartbeat</source>
        <translation>Heartbeat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames lost</source>
        <translation>Verlorene Frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bytes in / out</source>
        <translation>Bytes ein / aus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bad CRC</source>
        <translation>CRC-Fehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+48"/>
        <source>Mission</source>
        <translation>Mission</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected frames</source>
        <translation>Abgewiesene Frames</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames dropped by MAVLink 2 signing: unsigned, signed with another key, or replayed</source>
        <translation>Von der MAVLink-2-Signierung verworfene Frames: unsigniert, mit einem anderen Schlüssel signiert oder wiederholt</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Send Path</source>
        <translation>Pfad senden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Upload the planned path to the robot (MAVLink mission upload)</source>
        <translation>Den geplanten Pfad zum Roboter übertragen (MAVLink-Missions-Upload)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel the upload: the robot keeps its previous path</source>
        <translation>Die Übertragung abbrechen: Der Roboter behält seinen bisherigen Pfad</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+185"/>
        <source>%v / %m acknowledged</source>
        <translation>%v / %m bestätigt</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel.cpp" line="+2"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+76"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+2"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+1"/>
        <source>Continue</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+1"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brake, hold, and end the mission</source>
        <translation>Bremsen, halten und die Mission beenden</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+7"/>
        <source>Current waypoint: %L1 of %L2</source>
        <translation>Aktueller Wegpunkt: %L1 von %L2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No mission running</source>
        <translation>Keine Mission aktiv</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%L1 s ago</source>
        <translation>vor %L1 s</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%L1 signed (no signing key set)</source>
        <translation>%L1 signiert (kein Signierschlüssel gesetzt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%L1 (unsigned %L2, bad signature %L3, replayed %L4)</source>
        <translation>%L1 (unsigniert %L2, falsche Signatur %L3, wiederholt %L4)</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="-22"/>
        <source>The robot holds the path: %1</source>
        <translation>Der Roboter hat den Pfad gespeichert: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Upload failed: %1</source>
        <translation>Übertragung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>%1 done: %2</source>
        <translation>%1 ausgeführt: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="-215"/>
        <source>Waypoint %1 reached</source>
        <translation>Wegpunkt %1 erreicht</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel.cpp" line="-141"/>
        <source>TCP</source>
        <translation>TCP</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>host:port the robot or simulator listens on; this workstation connects to it (ArduPilot SITL: 127.0.0.1:5760)</source>
        <translation>host:port, an dem der Roboter oder Simulator lauscht; dieser Rechner verbindet sich dorthin (ArduPilot SITL: 127.0.0.1:5760)</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+3"/>
        <location line="+2"/>
        <source>The robot says: %1</source>
        <translation>Der Roboter meldet: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Choose a serial port.</source>
        <translation>Eine serielle Schnittstelle wählen.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&apos;%1&apos; is not a UDP address: write host:port, e.g. 127.0.0.1:14550</source>
        <translation>„%1“ ist keine UDP-Adresse: host:port schreiben, z. B. 127.0.0.1:14550</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&apos;%1&apos; is not a TCP address: write host:port, e.g. 127.0.0.1:5760</source>
        <translation>„%1“ ist keine TCP-Adresse: host:port schreiben, z. B. 127.0.0.1:5760</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Robot: %1</source>
        <translation>Roboter: %1</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>No path sent</source>
        <translation>Kein Pfad gesendet</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connecting...</source>
        <translation>Verbinde...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Waiting for the robot&apos;s heartbeat</source>
        <translation>Warte auf den Heartbeat des Roboters</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Online</source>
        <translation>Online</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+33"/>
        <source>Link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Link lost: %1</source>
        <translation>Verbindung verloren: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the device is gone</source>
        <translation>das Gerät ist verschwunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Link lost: no heartbeat from the robot</source>
        <translation>Verbindung verloren: kein Heartbeat vom Roboter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot connect: %1</source>
        <translation>Verbindung nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>none yet</source>
        <translation>noch keiner</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="-131"/>
        <source>Not sent: no robot online. Connect first.</source>
        <translation>Nicht gesendet: Kein Roboter online. Zuerst verbinden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not sent: an upload is still running.</source>
        <translation>Nicht gesendet: Eine Übertragung läuft noch.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sending a path of %1 waypoints</source>
        <translation>Sende einen Pfad mit %1 Wegpunkten</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Upload failed: %1. The robot keeps its previous path.</source>
        <translation>Übertragung fehlgeschlagen: %1. Der Roboter behält seinen bisherigen Pfad.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Send</source>
        <translation>Senden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resume</source>
        <translation>Wiederaufnehmen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 requested</source>
        <translation>%1 angefordert</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Emergency stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>No mission</source>
        <translation>Keine Mission</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uploading</source>
        <translation>Wird übertragen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ready: press Start</source>
        <translation>Bereit: Start drücken</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Holding (stopped)</source>
        <translation>Hält Position (gestoppt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Emergency-stopped</source>
        <translation>Not-Halt ausgelöst</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>none</source>
        <translation>keines</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>generic</source>
        <translation>generisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>armed</source>
        <translation>scharfgeschaltet</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>disarmed</source>
        <translation>entschärft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>: FAILSAFE</source>
        <translation>: FAILSAFE</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+89"/>
        <source>Not connected: %1</source>
        <translation>Nicht verbunden: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connecting to %1</source>
        <translation>Verbinde mit %1</translation>
    </message>
</context>
<context>
    <name>bd::ShortcutsDialog</name>
    <message>
        <location filename="../widgets/mainwindow/shortcuts_dialog.cpp" line="+28"/>
        <source>Draw with the tool (Brush: obstacles; Eraser: free)</source>
        <translation>Mit dem Werkzeug zeichnen (Pinsel: Hindernisse; Radierer: frei)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left drag</source>
        <translation>Linke Maustaste ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw the other state (Brush: free; Eraser: obstacles)</source>
        <translation>Den anderen Zustand zeichnen (Pinsel: frei; Radierer: Hindernisse)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right drag</source>
        <translation>Rechte Maustaste ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A square, a circle, a line in 45 degree steps</source>
        <translation>Ein Quadrat, ein Kreis, eine Linie in 45-Grad-Schritten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shift + drag</source>
        <translation>Umschalt + ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the start or the goal (any tool)</source>
        <translation>Start oder Ziel verschieben (jedes Werkzeug)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag S or G</source>
        <translation>S oder G ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan the map</source>
        <translation>Die Karte verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Middle drag, or Space + left drag</source>
        <translation>Mittlere Maustaste ziehen, oder Leertaste + links ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom at the cursor</source>
        <translation>Am Mauszeiger zoomen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl + wheel</source>
        <translation>Strg + Mausrad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scroll up and down, or sideways</source>
        <translation>Auf und ab oder seitwärts rollen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel, Shift + wheel</source>
        <translation>Mausrad, Umschalt + Mausrad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon: add a corner, close the polygon</source>
        <translation>Polygon: eine Ecke hinzufügen, das Polygon schließen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click; double-click or Enter</source>
        <translation>Klick; Doppelklick oder Eingabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon: remove the last corner, drop the polygon</source>
        <translation>Polygon: die letzte Ecke entfernen, das Polygon verwerfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Backspace; Esc</source>
        <translation>Rücktaste; Esc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: first step, last step</source>
        <translation>Schrittregler: erster Schritt, letzter Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home, End</source>
        <translation>Pos1, Ende</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: step back, step forward</source>
        <translation>Schrittregler: Schritt zurück, Schritt vor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left, Right</source>
        <translation>Links, Rechts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: previous phase, next phase</source>
        <translation>Schrittregler: vorige Phase, nächste Phase</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Page Up, Page Down</source>
        <translation>Bild auf, Bild ab</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: previous block, next block</source>
        <translation>Schrittregler: voriger Block, nächster Block</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl + Left, Ctrl + Right</source>
        <translation>Strg + Links, Strg + Rechts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: play or pause</source>
        <translation>Schrittregler: abspielen oder anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Space</source>
        <translation>Leertaste</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The mouse on the map, the Polygon tool, the Fill stepper</source>
        <translation>Die Maus auf der Karte, das Polygon-Werkzeug, der Schrittregler der Auffüllung</translation>
    </message>
</context>
<context>
    <name>bd::ToolsPanel</name>
    <message>
        <location filename="../widgets/panels/tools_panel.cpp" line="+36"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of the brush, eraser and line tools ([ and ] change it)</source>
        <translation>Breite von Pinsel, Radierer und Linienwerkzeug ([ und ] ändern sie)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brush size</source>
        <translation>Pinselgröße</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Left button: obstacle. Right button: free.
Drag S and G with any tool.
Space+drag or middle button: pan.</source>
        <translation>Linke Taste: Hindernis. Rechte Taste: frei.
S und G lassen sich mit jedem Werkzeug ziehen.
Leertaste+Ziehen oder mittlere Taste: verschieben.</translation>
    </message>
</context>
<context>
    <name>bd::TrackingPanel</name>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="+45"/>
        <source>Robot and controller</source>
        <translation>Roboter und Regler</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Robot profile: speed, turn rate and acceleration limits</source>
        <translation>Roboterprofil: Grenzen für Geschwindigkeit, Drehrate und Beschleunigung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Desired speed v_d on straight stretches (m/s)</source>
        <translation>Sollgeschwindigkeit v_d auf geraden Abschnitten (m/s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>v_d</source>
        <translation>v_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k1: gain on the along-track error (1/s)</source>
        <translation>k1: Verstärkung des Längsfehlers (1/s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k2: gain on the cross-track error (1/m^2)</source>
        <translation>k2: Verstärkung des Querfehlers (1/m^2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k3: gain on the heading error (1/m)</source>
        <translation>k3: Verstärkung des Kursfehlers (1/m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k2</source>
        <translation>k2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k3</source>
        <translation>k3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Initial offset in x (m)</source>
        <translation>Anfangsversatz in x (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial offset in y (m)</source>
        <translation>Anfangsversatz in y (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial heading offset (rad)</source>
        <translation>Anfänglicher Kursversatz (rad)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Offset x</source>
        <translation>Versatz x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>θ</source>
        <translation>θ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Process noise on v and w, standard deviation per step</source>
        <translation>Prozessrauschen auf v und w, Standardabweichung pro Schritt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Noise</source>
        <translation>Rauschen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Seed of the process noise</source>
        <translation>Startwert (Seed) des Prozessrauschens</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export plot…</source>
        <translation>Diagramm exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export log…</source>
        <translation>Protokoll exportieren…</translation>
    </message>
    <message>
        <location line="+32"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+92"/>
        <source>X (m)</source>
        <translation>X (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+0"/>
        <source>Y (m)</source>
        <translation>Y (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+1"/>
        <source>θ (rad)</source>
        <translation>θ (rad)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+2"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>error </source>
        <translation>Fehler </translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="-11"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+5"/>
        <source>reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+2"/>
        <source>robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="+3"/>
        <location filename="../widgets/tracking/tracking_panel_run.cpp" line="+74"/>
        <location line="+12"/>
        <source>Tracking</source>
        <translation>Bahnverfolgung</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+6"/>
        <source>v (m/s)</source>
        <translation>v (m/s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ω (rad/s)</source>
        <translation>ω (rad/s)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>reference v_d</source>
        <translation>Referenz v_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>command v</source>
        <translation>Stellgröße v</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reference ω_d</source>
        <translation>Referenz ω_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>command ω</source>
        <translation>Stellgröße ω</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>limit</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="+1"/>
        <source>Commands</source>
        <translation>Stellgrößen</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+8"/>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="-3"/>
        <source>driven</source>
        <translation>gefahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>robot on the link</source>
        <translation>Roboter an der Verbindung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Errors</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tracking errors of the last run: maximum, mean absolute, root mean square and final</source>
        <translation>Die Regelabweichungen des letzten Laufs: Maximum, mittlerer Betrag, quadratisches Mittel und Endwert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max abs.</source>
        <translation>Max. abs.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MAE</source>
        <translation>MAE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Final</source>
        <translation>Endwert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Position (m)</source>
        <translation>Position (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cross-track (m)</source>
        <translation>Querabweichung (m)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+30"/>
        <source>Set a path, then Run.</source>
        <translation>Legen Sie einen Pfad fest und klicken Sie dann auf „Starten“.</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Path of %L1 points ready: press Run.</source>
        <translation>Pfad mit %L1 Punkten bereit: klicken Sie auf „Starten“.</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_run.cpp" line="-43"/>
        <location line="+10"/>
        <location line="+33"/>
        <source>There is no path to follow: plan one first.</source>
        <translation>Es gibt keinen Pfad zum Folgen: Planen Sie zuerst einen.</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Simulating the robot along the path...</source>
        <translation>Der Roboter wird entlang des Pfads simuliert...</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+125"/>
        <source>%1: reference %2 m in %3 s; completion %4 s%5. Gains %6, %7, %8.</source>
        <translation>%1: Referenz %2 m in %3 s; Abschluss nach %4 s%5. Verstärkungen %6, %7, %8.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (did not reach the goal tolerance)</source>
        <translation> (Zieltoleranz nicht erreicht)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_export.cpp" line="+21"/>
        <location line="+25"/>
        <source>Nothing to export: run the tracking first.</source>
        <translation>Nichts zu exportieren: Führen Sie zuerst die Bahnverfolgung aus.</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>%1: choose a .png or .pdf file name</source>
        <translation>%1: Wählen Sie einen Dateinamen mit .png oder .pdf</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+5"/>
        <source>%1: cannot be written</source>
        <translation>%1: kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: cannot be written (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+6"/>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>PNG image (*.png);;PDF (*.pdf)</source>
        <translation>PNG-Bild (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+5"/>
        <source>Export log</source>
        <translation>Protokoll exportieren</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
</context>
</TS>
