<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ar">
<context>
    <name>AnimationExport</name>
    <message>
        <location filename="../widgets/fieldview/animation_export.cpp" line="+55"/>
        <source>&apos;%1&apos; is not a step range A..B (e.g. 0..40)</source>
        <translation>‏&apos;%1&apos; ليس نطاق خطوات A..B (مثلًا 0..40)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1..%2 runs backwards: the first step comes first</source>
        <translation>%1..%2 يسير إلى الخلف: الخطوة الأولى تأتي أولًا</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>There is no view &apos;%1&apos; (%2)</source>
        <translation>لا يوجد عرض &apos;%1&apos; (%2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Steps %1..%2 are not among the Fill panel&apos;s steps 0..%3</source>
        <translation>الخطوات %1..%2 ليست ضمن خطوات لوحة الملء 0..%3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 frames per second is not 1..%2</source>
        <translation>%1 إطارًا في الثانية ليس ضمن 1..%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The 3-D view needs OpenGL, which the &quot;%1&quot; platform has not (run under xvfb-run with QT_QPA_PLATFORM=xcb)</source>
        <translation>يحتاج العرض ثلاثي الأبعاد إلى OpenGL، وهو غير متوفر في المنصة &quot;%1&quot; (شغّله تحت xvfb-run مع QT_QPA_PLATFORM=xcb)</translation>
    </message>
</context>
<context>
    <name>AnimationWriter</name>
    <message>
        <location filename="../widgets/export/animation_writer.cpp" line="+40"/>
        <source>%1: an animation is a .gif or an .mp4 file</source>
        <translation>%1: الرسم المتحرك ملف ‎.gif أو ‎.mp4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1: المجلد %2 غير موجود</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: there is no picture to animate</source>
        <translation>%1: لا توجد صورة لتحريكها</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: cannot write frame %2</source>
        <translation>%1: تعذّرت كتابة الإطار %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: cannot finish the file</source>
        <translation>%1: تعذّر إنهاء الملف</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: cannot replace the file</source>
        <translation>%1: تعذّر استبدال الملف</translation>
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
        <translation>%1: كاتب الفيديو في OpenCV لا يملك مرمِّز MP4 (H.264 أو MPEG-4 من FFmpeg)</translation>
    </message>
</context>
<context>
    <name>CompareCsv</name>
    <message>
        <location filename="../widgets/compare/compare_csv.cpp" line="+65"/>
        <location line="+5"/>
        <location line="+3"/>
        <source>cannot write %1: %2</source>
        <translation>تتعذّر الكتابة في %1: %2</translation>
    </message>
</context>
<context>
    <name>CompareEntry</name>
    <message>
        <location filename="../widgets/compare/compare_entry.cpp" line="+49"/>
        <source>Bulldozer (exact)</source>
        <translation>البلدوزر (دقيق)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bulldozer (%1)</source>
        <translation>البلدوزر (%1)</translation>
    </message>
</context>
<context>
    <name>CompareFigure</name>
    <message>
        <location filename="../widgets/compare/compare_figure.cpp" line="+27"/>
        <source>Planner comparison</source>
        <translation>مقارنة المخطِّطات</translation>
    </message>
</context>
<context>
    <name>CompareRow</name>
    <message>
        <location filename="../widgets/compare/compare_row.cpp" line="+58"/>
        <source>Success</source>
        <translation>نجاح</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No path</source>
        <translation>لا يوجد مسار</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start invalid</source>
        <translation>البداية غير صالحة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Goal invalid</source>
        <translation>الهدف غير صالح</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trapped</source>
        <translation>محاصَر</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Too narrow</source>
        <translation>ضيّق جدًا</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Timed out</source>
        <translation>انتهت المهلة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled</source>
        <translation>أُلغي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid parameters</source>
        <translation>معاملات غير صالحة</translation>
    </message>
</context>
<context>
    <name>ConstructionStep</name>
    <message>
        <location filename="../widgets/fieldview/construction_step_text.cpp" line="+45"/>
        <source>Descent %1 of %2: </source>
        <translation>الانحدار %1 من %2: </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>block %1 (%2) is stuck: none of its %3 passable neighbours is lower. The fallback finishes the path with a grid Dijkstra.</source>
        <translation>الكتلة %1 (%2) عالقة: لا أحد من جيرانها القابلة للعبور وعددها %3 أدنى منها. يُكمِل البديلُ الاحتياطي المسارَ بخوارزمية دايكسترا على الشبكة.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>block %1 (%2) -&gt; block %3 (%4): the lowest of its %5 passable neighbours</source>
        <translation>من الكتلة %1 (%2) إلى الكتلة %3 (%4): الأدنى بين جيرانها القابلة للعبور وعددها %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>, the goal&apos;s block</source>
        <translation>، وهي كتلة الهدف</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Block %1 (search %2 of %3)</source>
        <translation>الكتلة %1 (البحث %2 من %3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>: no allowed pixel in this block, no point chosen</source>
        <translation>: لا يوجد بكسل مسموح به في هذه الكتلة، فلم تُختَر أي نقطة</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>, %1 initialisation: %2 agents at random, best %3 at %4</source>
        <translation>، تهيئة %1: %2 من الوكلاء في مواضع عشوائية، وأفضل قيمة %3 عند %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, %1 round %2 of %3: best %4 at %5 after %6 evaluations</source>
        <translation>، الجولة %2 من %3 في %1: أفضل قيمة %4 عند %5 بعد %6 من التقييمات</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>. The block&apos;s point: %1 (potential %2)</source>
        <translation>. نقطة الكتلة: %1 (الجهد %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Detour %1 of %2, %3 -&gt; %4</source>
        <translation>التحويلة %1 من %2، من %3 إلى %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>: kept straight</source>
        <translation>: أُبقي المقطع مستقيمًا</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, window %1 of %2 (%3 x %4 px), %5 pixels expanded: </source>
        <translation>، النافذة %1 من %2 (%3 × %4 px)، وُسِّع %5 بكسل: </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no way inside the window; it grows</source>
        <translation>لا يوجد طريق داخل النافذة؛ فهي تتّسع</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>found one of cost %1 px, but a way leaving the window could cost as little as %2 px; it grows</source>
        <translation>وُجد طريق كلفته %1 px، لكن طريقًا يغادر النافذة قد لا تتجاوز كلفته %2 px؛ فهي تتّسع</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the straight segment is free and no detour costs less: kept straight</source>
        <translation>القطعة المستقيمة حرّة ولا توجد تحويلة أقلّ كلفة: أُبقيت مستقيمة</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the detour (%1 px) is shorter than any way leaving the window (at least %2 px)</source>
        <translation>التحويلة (%1 px) أقصر من أي طريق يغادر النافذة (%2 px على الأقل)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the detour (%1 px), searched over the whole map</source>
        <translation>التحويلة (%1 px)، بعد البحث في الخريطة كلها</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Taut path (not in the paper): pulled tight round the corners in its corridor, %1 px before, %2 px after, %3 px shorter (%4 waypoints moved)</source>
        <translation>المسار المشدود (ليس في الورقة البحثية): شُدّ حول الزوايا داخل ممرّه، %1 بكسل قبل، %2 بكسل بعد، أقصر بمقدار %3 بكسل (نُقلت %4 من نقاط الطريق)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Shortcut %1 of %2 (pass %3): %4 dropped, %5 and %6 see each other</source>
        <translation>الاختصار %1 من %2 (التمريرة %3): حُذفت النقطة %4، إذ ترى النقطتان %5 و%6 إحداهما الأخرى</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the pack follows its three best wolves, alpha, beta and delta</source>
        <translation>يتبع القطيعُ أفضلَ ثلاثة ذئاب فيه: ألفا وبيتا ودلتا</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>each particle is pulled to its own best and to the swarm&apos;s best</source>
        <translation>يُجذَب كل جسيم نحو أفضل موضع له ونحو أفضل موضع للسرب</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the fittest individuals breed and the elite survives</source>
        <translation>يتكاثر الأفراد الأصلح وتبقى النخبة</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the bees search around the best food sources</source>
        <translation>يبحث النحل حول أفضل مصادر الغذاء</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>every pixel centre of the block is valued</source>
        <translation>يُقيَّم مركز كل بكسل في الكتلة</translation>
    </message>
</context>
<context>
    <name>DocumentFiles</name>
    <message>
        <location filename="../widgets/document/document_files.cpp" line="+46"/>
        <source>The start %1 lies in an obstacle.</source>
        <translation>نقطة البداية %1 تقع داخل عائق.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The goal %1 lies in an obstacle.</source>
        <translation>الهدف %1 يقع داخل عائق.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The goal %1 equals the start.</source>
        <translation>الهدف %1 مطابق لنقطة البداية.</translation>
    </message>
</context>
<context>
    <name>DocumentRobot</name>
    <message>
        <location filename="../widgets/document/document_robot.cpp" line="+58"/>
        <source>Point robot (the paper)</source>
        <translation>روبوت نقطي (كما في البحث)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pioneer 3-DX</source>
        <translation>Pioneer 3-DX</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Custom</source>
        <translation>مخصّص</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1, radius %2 m</source>
        <translation>%1، نصف القطر %2 م</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>, clearance %1 m</source>
        <translation>، الخلوص %1 م</translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <location filename="../widgets/export/figure_export.cpp" line="+31"/>
        <source>could not encode the PNG image</source>
        <translation>تعذّر ترميز صورة PNG</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>unknown image format &apos;.%1&apos; (use .png, .svg or .pdf)</source>
        <translation>صيغة صورة غير معروفة ‎&apos;.%1&apos;‎ (استخدم ‎.png‎ أو ‎.svg‎ أو ‎.pdf‎)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the figure is empty (0 x 0 pixels)</source>
        <translation>الشكل فارغ (0 × 0 بكسل)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>صورة PNG (*.png);;رسم SVG (*.svg);;مستند PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../widgets/mainwindow/main_window_files.cpp" line="+49"/>
        <source>Maps and scenarios (*.yaml *.yml *.png *.pgm *.ppm *.bmp *.jpg *.jpeg *.tif *.tiff *.map);;All files (*)</source>
        <translation>الخرائط والسيناريوهات (*.yaml *.yml *.png *.pgm *.ppm *.bmp *.jpg *.jpeg *.tif *.tiff *.map);;كل الملفات (*)</translation>
    </message>
</context>
<context>
    <name>ParameterChoice</name>
    <message>
        <location filename="../widgets/common/parameter_names.cpp" line="+73"/>
        <source>Paper&apos;s ramp</source>
        <translation>منحدر البحث</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Priority-Flood</source>
        <translation>الإغراق بالأولوية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Literal ramp</source>
        <translation>المنحدر الحرفي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free space</source>
        <translation>عبر الفراغ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>GWO (grey wolves)</source>
        <translation>GWO (الذئاب الرمادية)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PSO (particle swarm)</source>
        <translation>PSO (سرب الجسيمات)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GA (genetic algorithm)</source>
        <translation>GA (الخوارزمية الجينية)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ABC (bee colony)</source>
        <translation>ABC (مستعمرة النحل)</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Geometric (8 neighbours)</source>
        <translation>هندسية (٨ جيران)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exact (every pixel)</source>
        <translation>دقيق (كل بكسل)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Full</source>
        <translation>كاملة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s only</source>
        <translation>مراحل البحث فقط</translation>
    </message>
</context>
<context>
    <name>ParameterName</name>
    <message>
        <location line="-54"/>
        <source>Block size</source>
        <translation>حجم الكتلة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill</source>
        <translation>الردم</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block neighbours</source>
        <translation>جيران الكتلة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optimizer</source>
        <translation>المُحسِّن</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Population</source>
        <translation>حجم المجتمع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Iterations</source>
        <translation>التكرارات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random seed</source>
        <translation>بذرة العشوائية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot radius</source>
        <translation>نصف قطر الروبوت</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clearance</source>
        <translation>الخلوص</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortcuts</source>
        <translation>الاختصارات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Taut path</source>
        <translation>المسار المشدود</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Corridor check</source>
        <translation>فحص الممر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re-route in clutter</source>
        <translation>إعادة توجيه بين العوائق</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stages</source>
        <translation>المراحل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dijkstra fallback</source>
        <translation>دايكسترا احتياطيًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detour margin</source>
        <translation>هامش التحويلة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Attraction</source>
        <translation>الجذب</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Repulsion</source>
        <translation>التنافر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Obstacle width (sigma)</source>
        <translation>عرض العائق (سيغما)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step length</source>
        <translation>طول الخطوة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most steps</source>
        <translation>أقصى عدد من الخطوات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window</source>
        <translation>النافذة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adapt</source>
        <translation>التكيّف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most adaptations</source>
        <translation>أقصى عدد من مرات التكيّف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance</source>
        <translation>التفاوت المسموح</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Relaxation (omega)</source>
        <translation>الاسترخاء (أوميغا)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>العيّنات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optimisation time</source>
        <translation>زمن التحسين</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Range</source>
        <translation>المدى</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Goal bias</source>
        <translation>الانحياز للهدف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Most samples</source>
        <translation>أقصى عدد من العيّنات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simplify</source>
        <translation>التبسيط</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Grid resolution</source>
        <translation>دقّة الشبكة</translation>
    </message>
</context>
<context>
    <name>ParametersPanel</name>
    <message>
        <location filename="../widgets/panels/parameters_panel.cpp" line="+41"/>
        <source>
Range %L1 to %L2, default %3</source>
        <translation>
المدى من %L1 إلى %L2، القيمة الافتراضية %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+5"/>
        <source>
Default %1</source>
        <translation>
القيمة الافتراضية %1</translation>
    </message>
</context>
<context>
    <name>PathExport</name>
    <message>
        <location filename="../widgets/export/path_export.cpp" line="+85"/>
        <source>a mission file is in latitude / longitude: give the map its geodetic datum first (Edit &gt; Geodetic Datum...)</source>
        <translation>يستخدم ملف المهمّة خط العرض / خط الطول: حدّد للخريطة مرجعها الجيوديسي أولًا (تحرير &gt; المرجع الجيوديسي...)</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>unknown path format &apos;.%1&apos; (use .csv, .json, .yaml, .plan or .waypoints)</source>
        <translation>صيغة مسار غير معروفة ‎&apos;.%1&apos;‎ (استخدم ‎.csv‎ أو ‎.json‎ أو ‎.yaml‎ أو ‎.plan‎ أو ‎.waypoints‎)</translation>
    </message>
</context>
<context>
    <name>PlanSummary</name>
    <message>
        <location filename="../widgets/planning/plan_summary.cpp" line="+28"/>
        <source>invalid</source>
        <translation>غير صالح</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>in obstacle</source>
        <translation>داخل عائق</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>outside the map</source>
        <translation>خارج الخريطة</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>; clearance %L1 m at %2, wanted %L3 m: %4</source>
        <translation>؛ الخلوص %L1 م عند %2، والمطلوب %L3 م: %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>met</source>
        <translation>متحقّق</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not met</source>
        <translation>غير متحقّق</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+71"/>
        <source>No path</source>
        <translation>لا يوجد مسار</translation>
    </message>
    <message>
        <location line="-69"/>
        <source>Start %1 %2</source>
        <translation>البداية %1 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Goal %1 %2</source>
        <translation>الهدف %1 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trapped at %1</source>
        <translation>محاصَر عند %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+65"/>
        <source>Trapped</source>
        <translation>محاصَر</translation>
    </message>
    <message>
        <location line="-62"/>
        <source>Too narrow for the robot: the passage at %1 is %L2 m wide, the robot needs %L3 m</source>
        <translation>الممر ضيّق جدًا على الروبوت: عرض الممر عند %1 هو %L2 م، والروبوت يحتاج %L3 م</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>%L1 m in %L2 ms</source>
        <translation>%L1 م في %L2 مللي ثانية</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, clearance not met</source>
        <translation>، الخلوص غير محقَّق</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Too narrow: needs %L1 m</source>
        <translation>ضيّق جدًا: يحتاج %L1 م</translation>
    </message>
    <message>
        <location line="-57"/>
        <location line="+59"/>
        <source>Too narrow</source>
        <translation>ضيّق جدًا</translation>
    </message>
    <message>
        <location line="-57"/>
        <location line="+59"/>
        <source>Timed out</source>
        <translation>انتهت المهلة</translation>
    </message>
    <message>
        <location line="-57"/>
        <source>Cancelled</source>
        <translation>أُلغي</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+57"/>
        <source>Invalid parameters</source>
        <translation>معاملات غير صالحة</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>%L1 px (%L2 m) in %L3 ms</source>
        <translation>%L1 بكسل (%L2 م) في %L3 مللي ثانية</translation>
    </message>
</context>
<context>
    <name>PlannerName</name>
    <message>
        <location filename="../widgets/common/parameter_names.cpp" line="-45"/>
        <source>Bulldozer</source>
        <translation>البلدوزر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A*</source>
        <translation>A*</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fluid</source>
        <translation>الموائع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>APF</source>
        <translation>APF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive APF</source>
        <translation>APF متكيّف</translation>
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
        <translation>حقل جهد مقسَّم إلى كتل، تُردَم فيه الحدود الدنيا المحلية بمنحدر، ثم انحدار عبر الكتل بتحسين الذئب الرمادي، مع تحويلات بخوارزمية دايكسترا واختصارات.
تقنية البلدوزر (shared/paper/bulldozer-paper.tex).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>block size s in pixels</source>
        <translation>حجم الكتلة s بالبكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>backfill: paper (the paper&apos;s ramp, terminating), flood (Priority-Flood with epsilon) or literal (the published ramp taken literally: stops where it cycles)</source>
        <translation>الردم: paper (منحدر البحث، ينتهي دائمًا) أو flood (خوارزمية Priority-Flood مع إبسيلون) أو literal (المنحدر المنشور بحرفيته: يتوقف حيث يدخل في حلقة)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>block neighbours: free (joined by free space) or geometric (the paper&apos;s 8 neighbours)</source>
        <translation>جيران الكتلة: free (متّصلة عبر فضاء حرّ) أو geometric (الجيران الثمانية كما في البحث)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>how the point inside each block is chosen</source>
        <translation>طريقة اختيار النقطة داخل كل كتلة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>optimizer population (wolves, particles, ...)</source>
        <translation>حجم مجتمع المُحسِّن (الذئاب، الجسيمات، ...)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>optimizer iterations per block</source>
        <translation>عدد تكرارات المُحسِّن لكل كتلة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>random seed: same seed, same path</source>
        <translation>البذرة العشوائية: البذرة نفسها تعطي المسار نفسه</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>robot radius in metres (obstacles inflated)</source>
        <translation>نصف قطر الروبوت بالمتر (تُوسَّع العوائق به)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>metres beyond the robot radius the path keeps from obstacles where the map has room</source>
        <translation>الأمتار التي يحفظها المسار من العوائق زيادةً على نصف قطر الروبوت حيث تتّسع الخريطة</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>drop waypoints whose neighbours see each other</source>
        <translation>حذف نقاط الطريق التي يرى جاراها أحدهما الآخر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>after the shortcuts, pull the path taut around the obstacle corners in its own corridor (not in the paper)</source>
        <translation>بعد الاختصارات، شدّ المسار حول زوايا العوائق داخل ممرّه نفسه (ليس في البحث)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>after the taut path, replace each stretch of six waypoints by the grid&apos;s shortest path between its ends in its box, pulled taut, when shorter: shorter paths in clutter, slower (not in the paper)</source>
        <translation>بعد المسار المشدود، استبدال كل مقطع من ست نقاط طريق بأقصر مسار شبكي بين طرفيه داخل مستطيله، بعد شدّه، إن كان أقصر: مسارات أقصر بين العوائق الكثيفة، وأبطأ (ليس في البحث)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>after the descent, find a near-shortest chain of blocks (weighted A* on the block graph); when the descent&apos;s chain is more than 3% longer, build the path through that one instead, and when it is less than 10% longer, through both, keeping the shorter (not in the paper)</source>
        <translation>بعد الانحدار، ابحث عن سلسلة كتل شبه أقصر (A* موزون على مخطط الكتل)؛ إذا كانت سلسلة الانحدار أطول بأكثر من 3% فابنِ المسار عبرها بدلًا منها، وإذا كانت أطول بأقل من 10% فابنِه عبر الاثنتين واحتفظ بالأقصر (ليس في البحث)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>full (the paper&apos;s stages, the corridor check and the taut path) or paper (exactly the paper&apos;s construction: no corridor check, no taut path, whatever --corridor and --taut say)</source>
        <translation>full (مراحل البحث مع فحص الممرّ والمسار المشدود) أو paper (بناء البحث بعينه: لا فحص للممرّ ولا مسار مشدود، أيًّا كانت قيمتا ‎--corridor و‎--taut)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>if the block descent is stuck, finish with a grid Dijkstra (reported in diagnostics)</source>
        <translation>إذا علِق الانحدار عبر الكتل، يُكمَل المسار بخوارزمية دايكسترا على الشبكة (يُذكر ذلك في التشخيص)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>first detour window margin in blocks (it grows until the detour is the shortest)</source>
        <translation>هامش نافذة التحويلة الأولى بالكتل (يتّسع حتى تصبح التحويلة الأقصر)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>field: a, attraction per pixel</source>
        <translation>الحقل: a، التجاذب لكل بكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>field: b, height of one obstacle bump</source>
        <translation>الحقل: b، ارتفاع نتوء العائق الواحد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>field: Gaussian width sx = sy in pixels</source>
        <translation>الحقل: عرض دالة غاوس sx = sy بالبكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8-connected A* with the octile heuristic, no corner cutting, on a resampled grid.
Hart, Nilsson and Raphael 1968; lengths match the Moving AI benchmarks&apos; optima.</source>
        <translation>خوارزمية A* بثمانية اتجاهات مع الاستدلال الثُّماني، دون قطع الزوايا، على شبكة مُعاد أخذ عيّناتها.
هارت ونيلسون ورافائيل 1968؛ تطابق الأطوال القيم المثلى لمعايير Moving AI.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>cells along the map&apos;s longer side (0 = one cell per pixel); a cell is blocked if any pixel in it is</source>
        <translation>عدد الخلايا على امتداد الضلع الأطول للخريطة (0 = خلية لكل بكسل)؛ تُعدّ الخلية محجوبة إذا كان أي بكسل فيها محجوبًا</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>robot radius in metres: obstacles are grown by it before planning</source>
        <translation>نصف قطر الروبوت بالمتر: تُوسَّع العوائق به قبل التخطيط</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Harmonic potential (Laplace on free space by SOR) and steepest descent: fluid flow.
Connolly, Burns and Weiss 1990; Kim and Khosla 1992.</source>
        <translation>جهد توافقي (معادلة لابلاس على الفضاء الحرّ بطريقة SOR) وانحدار أشدّ: تدفّق الموائع.
كونولي وبيرنز ووايس 1990؛ كيم وخوسلا 1992.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>most SOR sweeps over the map</source>
        <translation>الحدّ الأقصى لعدد تمريرات SOR على الخريطة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stop when no pixel changes by more than this, relative to its value</source>
        <translation>التوقّف عندما لا يتغيّر أي بكسل بأكثر من هذه النسبة من قيمته</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>over-relaxation factor (0 = the optimum for a square, 2 / (1 + sin(pi / n)))</source>
        <translation>معامل فرط الاسترخاء (0 = القيمة المثلى لمربّع، 2 / (1 + sin(pi / n)))</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Standard artificial potential field: gradient descent on the Bulldozer field.
Khatib 1986; it stops with LocalMinimum where the field traps it.</source>
        <translation>حقل الجهد الاصطناعي القياسي: انحدار تدرّجي على حقل البلدوزر.
خطيب 1986؛ يتوقّف بالحالة LocalMinimum حيث يحاصره الحقل.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>length of one descent step in px</source>
        <translation>طول خطوة الانحدار الواحدة بالبكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>give up (LocalMinimum) after this many steps</source>
        <translation>الاستسلام (LocalMinimum) بعد هذا العدد من الخطوات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>trap test: steps over which the robot must move a quarter of what it stepped</source>
        <translation>اختبار الحصار: عدد الخطوات التي يجب أن يتحرّك خلالها الروبوت ربع ما خطاه</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a: attraction per px of distance to the goal</source>
        <translation>a: التجاذب لكل بكسل من المسافة إلى الهدف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>b: height of one obstacle cell&apos;s Gaussian bump</source>
        <translation>b: ارتفاع نتوء غاوس لخلية العائق الواحدة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sx = sy: width of the Gaussian bumps in px</source>
        <translation>sx = sy: عرض نتوءات غاوس بالبكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive-gain APF: descent whose attractive/repulsive gains change at each trap.
Khatib 1986 with a gain-adaptation rule (see apf_planners.h); the paper&apos;s ref. [82].</source>
        <translation>حقل جهد اصطناعي بكسب متكيّف: انحدار يتغيّر فيه كسبا التجاذب والتنافر عند كل حصار.
خطيب 1986 مع قاعدة لتكييف الكسب (انظر apf_planners.h)؛ المرجع [82] في البحث.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>percent by which the gains change at each trap (kr up, ka down)</source>
        <translation>النسبة المئوية لتغيّر الكسبين عند كل حصار (يزداد kr ويقلّ ka)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>traps survived before giving up</source>
        <translation>عدد مرّات الحصار المتجاوَزة قبل الاستسلام</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s probabilistic roadmap, stopped at its first exact solution.
Kavraki, Svestka, Latombe and Overmars 1996.</source>
        <translation>خريطة الطرق الاحتمالية من OMPL، تتوقّف عند أول حلّ دقيق.
كافراكي وسفيستكا ولاتومب وأوفرمارس 1996.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>roadmap milestones built before the query (grows on until solved)</source>
        <translation>معالم خريطة الطرق المبنية قبل الاستعلام (تستمرّ في النموّ حتى الحلّ)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>seconds to keep growing the roadmap after the first solution (0 = stop at the first; &gt;0 is time-dependent)</source>
        <translation>الثواني التي تستمرّ فيها خريطة الطرق في النموّ بعد الحلّ الأول (0 = التوقّف عند الأول؛ أكبر من 0 يجعل النتيجة مرتبطة بالزمن)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>give up (NoPath) after drawing this many random states</source>
        <translation>الاستسلام (NoPath) بعد سحب هذا العدد من الحالات العشوائية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>seed of every random generator</source>
        <translation>بذرة كل مولّد أعداد عشوائية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shorten the path by straight-line shortcuts</source>
        <translation>تقصير المسار باختصارات بخطوط مستقيمة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s rapidly-exploring random tree, stopped at its first exact solution.
LaValle 1998.</source>
        <translation>شجرة الاستكشاف العشوائي السريع RRT من OMPL، تتوقّف عند أول حلّ دقيق.
لافال 1998.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>longest tree edge in px (0 = OMPL&apos;s default, a fifth of the map&apos;s diagonal)</source>
        <translation>أطول حافة في الشجرة بالبكسل (0 = القيمة الافتراضية في OMPL، خُمس قطر الخريطة)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>probability of sampling the goal itself</source>
        <translation>احتمال أخذ الهدف نفسه عيّنةً</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s asymptotically optimal RRT*, returning its best path after N iterations.
Karaman and Frazzoli 2011.</source>
        <translation>خوارزمية RRT* المثلى تقاربيًا من OMPL، تعيد أفضل مسار لديها بعد N تكرارًا.
كرامان وفراتسولي 2011.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>iterations before the best path is returned</source>
        <translation>عدد التكرارات قبل إعادة أفضل مسار</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OMPL&apos;s bidirectional RRT-Connect, stopped at its first exact solution.
Kuffner and LaValle 2000.</source>
        <translation>خوارزمية RRT-Connect ثنائية الاتجاه من OMPL، تتوقّف عند أول حلّ دقيق.
كوفنر ولافال 2000.</translation>
    </message>
</context>
<context>
    <name>Prompter</name>
    <message>
        <location filename="../widgets/common/prompter.cpp" line="+13"/>
        <source>Unsaved Changes</source>
        <translation>تغييرات غير محفوظة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the changes to %1?</source>
        <translation>هل تريد حفظ التغييرات على %1؟</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>an unsaved map</source>
        <translation>خريطة غير محفوظة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore Unsaved Work</source>
        <translation>استعادة العمل غير المحفوظ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bulldozer Studio did not close cleanly. Restore the work on %1 autosaved at %2?</source>
        <translation>لم يُغلَق Bulldozer Studio بشكل سليم. هل تريد استعادة العمل على %1 المحفوظ تلقائيًا في %2؟</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Start the Robot Again</source>
        <translation>تشغيل الروبوت مجدّدًا</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Resume</source>
        <translation>استئناف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re-plan From Here</source>
        <translation>إعادة التخطيط من هنا</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From Waypoint 1</source>
        <translation>من نقطة الطريق 1</translation>
    </message>
</context>
<context>
    <name>RobotFixes</name>
    <message>
        <location filename="../widgets/planning/robot_fixes.cpp" line="+38"/>
        <source>Robot: Point</source>
        <translation>الروبوت: نقطة</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Smaller robot: radius %1 m</source>
        <translation>روبوت أصغر: نصف القطر %1 م</translation>
    </message>
</context>
<context>
    <name>TraceCursor</name>
    <message>
        <location filename="../widgets/fieldview/trace_step_text.cpp" line="+32"/>
        <source>No local minimum: nothing to fill</source>
        <translation>لا يوجد حدّ أدنى محلي: لا شيء لردمه</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step 0 of %1: before the fill</source>
        <translation>الخطوة 0 من %1: قبل الردم</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Step %1 of %2: block %3 (its part node %4) raised %5 -&gt; %6</source>
        <translation>الخطوة %1 من %2: رُفعت الكتلة %3 (جزؤها، العقدة %4) من %5 إلى %6</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Step %1 of %2: block %3 raised %4 -&gt; %5</source>
        <translation>الخطوة %1 من %2: رُفعت الكتلة %3 من %4 إلى %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The literal ramp cycles at iteration %1: block %2, raised at iteration %3 to %4, is a local minimum again (all its neighbours are higher), so the rule would raise it lower and lower for ever. The fill stops here; the default ramp does not cycle.</source>
        <translation>يدخل المنحدر الحرفي في حلقة عند التكرار %1: الكتلة %2، التي رُفعت في التكرار %3 إلى %4، أصبحت نهاية صغرى محلية من جديد (كل جيرانها أعلى منها)، فستظل القاعدة ترفعها إلى قيم أدنى فأدنى بلا نهاية. يتوقف الردم هنا؛ أما المنحدر الافتراضي فلا يدخل في حلقة.</translation>
    </message>
</context>
<context>
    <name>Undo Commands</name>
    <message>
        <location filename="../widgets/document/change_parameter.cpp" line="+25"/>
        <source>Change %1</source>
        <translation>تغيير %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Change Planner to %1</source>
        <translation>تغيير المخطِّط إلى %1</translation>
    </message>
    <message>
        <location filename="../widgets/document/clear_map.cpp" line="+21"/>
        <source>Clear Map</source>
        <translation>مسح الخريطة</translation>
    </message>
    <message>
        <location filename="../widgets/document/map_document.cpp" line="+124"/>
        <source>Change Robot to %1</source>
        <translation>تغيير الروبوت إلى %1</translation>
    </message>
    <message>
        <location filename="../widgets/document/move_marker.cpp" line="+13"/>
        <source>Move Start</source>
        <translation>نقل البداية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move Goal</source>
        <translation>نقل الهدف</translation>
    </message>
    <message>
        <location filename="../widgets/document/new_map.cpp" line="+16"/>
        <source>New Map %1 x %2</source>
        <translation>خريطة جديدة %1 × %2</translation>
    </message>
    <message>
        <location filename="../widgets/document/resize_map.cpp" line="+31"/>
        <source>Resize Map to %1 x %2</source>
        <translation>تغيير حجم الخريطة إلى %1 × %2</translation>
    </message>
    <message>
        <location filename="../widgets/document/set_datum.cpp" line="+13"/>
        <source>Set Geodetic Datum</source>
        <translation>تعيين المرجع الجيوديسي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove Geodetic Datum</source>
        <translation>إزالة المرجع الجيوديسي</translation>
    </message>
    <message>
        <location filename="../widgets/document/paint_cells.cpp" line="+14"/>
        <source>Brush</source>
        <translation>فرشاة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eraser</source>
        <translation>ممحاة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line</source>
        <translation>خط</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rectangle</source>
        <translation>مستطيل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ellipse</source>
        <translation>قطع ناقص</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon</source>
        <translation>مضلّع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bucket Fill</source>
        <translation>تعبئة</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Eraser (draw)</source>
        <translation>ممحاة (رسم)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (erase)</source>
        <translation>%1 (مسح)</translation>
    </message>
</context>
<context>
    <name>ViewExport</name>
    <message>
        <location filename="../widgets/fieldview/view_export.cpp" line="+17"/>
        <source>Export View</source>
        <translation>تصدير العرض</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot Export View</source>
        <translation>تعذّر تصدير العرض</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export View...</source>
        <translation>تصدير العرض...</translation>
    </message>
</context>
<context>
    <name>bd::AboutDialog</name>
    <message>
        <location filename="../widgets/mainwindow/about_dialog.cpp" line="+86"/>
        <source>About Bulldozer Studio</source>
        <translation>حول Bulldozer Studio</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Draw and edit maps, place start and goal, plan paths for a mobile robot with the Bulldozer technique, compare it with the baselines, follow the path with a tracking controller and send it to a robot.</source>
        <translation>ارسم الخرائط وحرّرها، وضع نقطتي البداية والهدف، وخطّط مسارات لروبوت متنقّل بتقنية البلدوزر، وقارنها بالطرق المرجعية، وتتبّع المسار بمتحكّم تتبّع، ثم أرسله إلى روبوت.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The paper it implements:</source>
        <translation>البحث الذي يطبّقه البرنامج:</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+9"/>
        <source>Licence</source>
        <translation>الترخيص</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Bulldozer Studio&apos;s own source code is under the MIT licence. The application as built links QCustomPlot and Qt Data Visualization, which are under the GPL version 3, so the application as a whole is distributed under the terms of the GPL version 3 or later.</source>
        <translation>الشيفرة المصدرية الخاصة بـ Bulldozer Studio مرخّصة برخصة MIT. يرتبط التطبيق عند بنائه بمكتبتَي QCustomPlot وQt Data Visualization المرخّصتين برخصة GPL الإصدار 3، ولذلك يُوزَّع التطبيق ككل وفق شروط رخصة GPL الإصدار 3 أو أحدث.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Libraries</source>
        <translation>المكتبات</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Library</source>
        <translation>المكتبة</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>الإصدار</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Qt version at run time: %1</source>
        <translation>إصدار Qt أثناء التشغيل: %1</translation>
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
        <translation>تصدير رسم متحرك</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Blocks</source>
        <translation>الكتل</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Field 2-D</source>
        <translation>الحقل ثنائي الأبعاد</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Field 3-D</source>
        <translation>الحقل ثلاثي الأبعاد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path construction</source>
        <translation>بناء المسار</translation>
    </message>
    <message>
        <location line="+18"/>
        <source> frames/s</source>
        <translation> إطار/ث</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Animated GIF (.gif)</source>
        <translation>GIF متحرك (.gif)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MP4 video (.mp4)</source>
        <translation>فيديو MP4 (.mp4)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>View:</source>
        <translation>العرض:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From step:</source>
        <translation>من الخطوة:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To step:</source>
        <translation>إلى الخطوة:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame rate:</source>
        <translation>معدل الإطارات:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format:</source>
        <translation>الصيغة:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export...</source>
        <translation>تصدير...</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 frames, one per step with its caption: %2 s at %3 frames/s.</source>
        <translation>%1 إطارًا، إطار لكل خطوة مع شرحها: %2 ث بمعدل %3 إطار/ث.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Plan a map with the Bulldozer planner first: the animation shows its fill step by step.</source>
        <translation>خطِّط خريطة بمخطِّط Bulldozer أولًا: يعرض الرسم المتحرك ملأه خطوة بخطوة.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Animated GIF (*.gif)</source>
        <translation>GIF متحرك (*.gif)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MP4 video (*.mp4)</source>
        <translation>فيديو MP4 (*.mp4)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Writing %1...</source>
        <translation>جارٍ كتابة %1...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cannot Export Animation</source>
        <translation>تعذّر تصدير الرسم المتحرك</translation>
    </message>
</context>
<context>
    <name>bd::BlockSearchView</name>
    <message>
        <location filename="../widgets/fieldview/block_search_view.cpp" line="+97"/>
        <source>x (px)</source>
        <translation>x (بكسل)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (بكسل)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>round</source>
        <translation>الجولة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>best potential</source>
        <translation>أفضل جهد</translation>
    </message>
</context>
<context>
    <name>bd::BlockView</name>
    <message>
        <location filename="../widgets/fieldview/block_view.cpp" line="+152"/>
        <source>1 step</source>
        <translation>خطوة واحدة</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 steps</source>
        <translation>%1 خطوات</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Steepest descent from block %1: trapped in block %2 after %3</source>
        <translation>الانحدار الأشدّ من الكتلة %1: يُحاصَر في الكتلة %2 بعد %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steepest descent from block %1: reaches the goal&apos;s block %2 in %3</source>
        <translation>الانحدار الأشدّ من الكتلة %1: يصل إلى كتلة الهدف %2 في %3</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Blocks</source>
        <translation>الكتل</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Block %1, part %2: %3</source>
        <translation>الكتلة %1، الجزء %2: %3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, part of %2 (%3)</source>
        <translation>%1، جزء من %2 (%3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> impassable</source>
        <translation> غير قابلة للعبور</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No neighbours.</source>
        <translation>لا جيران لها.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neighbours: %1.</source>
        <translation>الجيران: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not a local minimum: it is the goal&apos;s block.</source>
        <translation>ليست حدًّا أدنى محليًا: إنها كتلة الهدف.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not a local minimum: it is impassable.</source>
        <translation>ليست حدًّا أدنى محليًا: إنها غير قابلة للعبور.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not a local minimum: neighbour %1 is lower (%2 &lt; %3).</source>
        <translation>ليست حدًّا أدنى محليًا: الجارة %1 أدنى منها (%2 &lt; %3).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A local minimum: it has no enterable neighbour.</source>
        <translation>حدّ أدنى محلي: ليس لها جار يمكن دخوله.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>A local minimum: none of its %n enterable neighbour(s) is lower.</source>
        <translation>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
            <numerusform>حدّ أدنى محلي: لا أحد من جيرانها التي يمكن دخولها وعددها %n أدنى منها.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Raised at this step.</source>
        <translation>رُفعت في هذه الخطوة.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No blocks yet: plan a map to see them.</source>
        <translation>لا توجد كتل بعد: خطّط على خريطة لرؤيتها.</translation>
    </message>
    <message>
        <location line="+168"/>
        <source>id</source>
        <translation>المعرّف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>value</source>
        <translation>القيمة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>local minimum</source>
        <translation>حدّ أدنى محلي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the goal&apos;s block</source>
        <translation>كتلة الهدف</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>raised at this step</source>
        <translation>رُفعت في هذه الخطوة</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the descent&apos;s next block</source>
        <translation>الكتلة التالية في الانحدار</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>its neighbours</source>
        <translation>جيرانها</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>impassable</source>
        <translation>غير قابلة للعبور</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no route to the goal</source>
        <translation>لا طريق إلى الهدف</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>steepest block descent</source>
        <translation>أشد انحدار بين الكتل</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>planned path</source>
        <translation>المسار المخطَّط</translation>
    </message>
    <message>
        <location line="+123"/>
        <source>Block %1 is cut by a wall into %2 parts: %3</source>
        <translation>يقسم جدارٌ الكتلةَ %1 إلى %2 من الأجزاء: %3</translation>
    </message>
    <message>
        <location line="-388"/>
        <source>Block %1: %2</source>
        <translation>الكتلة %1: %2</translation>
    </message>
    <message>
        <location line="+386"/>
        <source>node %1: %2</source>
        <translation>العقدة %1: %2</translation>
    </message>
</context>
<context>
    <name>bd::BrushTool</name>
    <message>
        <location filename="../widgets/tools/brush_tool.h" line="+17"/>
        <source>Brush</source>
        <translation>فرشاة</translation>
    </message>
</context>
<context>
    <name>bd::BucketFillTool</name>
    <message>
        <location filename="../widgets/tools/bucket_fill_tool.h" line="+15"/>
        <source>Bucket Fill</source>
        <translation>تعبئة</translation>
    </message>
</context>
<context>
    <name>bd::CanvasToolTips</name>
    <message>
        <location filename="../widgets/mainwindow/canvas_tooltips.cpp" line="+35"/>
        <source>Start (S): drag it with any tool to move it</source>
        <translation>البداية (S): اسحبها بأي أداة لنقلها</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Goal (G): drag it with any tool to move it</source>
        <translation>الهدف (G): اسحبه بأي أداة لنقله</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot, where it last reported itself; the orange line is the trail it drove</source>
        <translation>الروبوت حيث أبلغ عن موقعه آخر مرة؛ الخط البرتقالي هو الأثر الذي قطعه</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Block point: the point the optimizer chose inside its block for the path to pass through. The shortcuts and the taut path may leave it off the final path.</source>
        <translation>نقطة الكتلة: النقطة التي اختارها المُحسِّن داخل كتلتها ليمرّ بها المسار. قد تتركها الاختصارات والمسار المشدود خارج المسار النهائي.</translation>
    </message>
</context>
<context>
    <name>bd::CompareChart</name>
    <message>
        <location filename="../widgets/compare/compare_chart.cpp" line="+114"/>
        <source>Path length</source>
        <translation>طول المسار</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length (px)</source>
        <translation>الطول (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning time</source>
        <translation>زمن التخطيط</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time (ms, log scale)</source>
        <translation>الزمن (ms، مقياس لوغاريتمي)</translation>
    </message>
</context>
<context>
    <name>bd::CompareDock</name>
    <message>
        <location filename="../widgets/compare/compare_dock.cpp" line="+14"/>
        <source>Compare</source>
        <translation>المقارنة</translation>
    </message>
</context>
<context>
    <name>bd::ComparePanel</name>
    <message>
        <location filename="../widgets/compare/compare_panel.cpp" line="+98"/>
        <source>Run</source>
        <translation>تشغيل</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan with every ticked planner on the current map, start and goal</source>
        <translation>خطّط بكل مخطِّط محدَّد على الخريطة ونقطتي البداية والهدف الحالية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export table...</source>
        <translation>تصدير الجدول...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export figure...</source>
        <translation>تصدير الشكل...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Timed runs:</source>
        <translation>التشغيلات المقيسة:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Each planner runs once to warm up, then this many times; the table shows the median time and the range</source>
        <translation>يعمل كل مخطِّط مرة للإحماء ثم هذا العدد من المرات؛ يعرض الجدول الزمن الوسيط والمدى</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The planners to compare; Bulldozer with the Parameters panel&apos;s values, the others with their defaults, all with fixed seeds</source>
        <translation>المخطِّطات المراد مقارنتها؛ البلدوزر بقيم لوحة المعاملات، والبقية بقيمها الافتراضية، وجميعها ببذور ثابتة</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>There is no map to plan on: open a map or make a new one first.</source>
        <translation>لا توجد خريطة للتخطيط عليها: افتح خريطة أو أنشئ خريطة جديدة أولًا.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The start is outside the map or on an obstacle: drag S to a free pixel.</source>
        <translation>نقطة البداية خارج الخريطة أو على عائق: اسحب S إلى بكسل حرّ.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The goal is outside the map or on an obstacle: drag G to a free pixel.</source>
        <translation>الهدف خارج الخريطة أو على عائق: اسحب G إلى بكسل حرّ.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No planner is ticked: tick at least one planner to compare.</source>
        <translation>لم يُحدَّد أي مخطِّط: حدّد مخطِّطًا واحدًا على الأقل للمقارنة.</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1 of %2: %3</source>
        <translation>%1 من %2: %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning with %1...</source>
        <translation>جارٍ التخطيط باستخدام %1...</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Cancelled</source>
        <translation>أُلغي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled after %1 of %2 planners.</source>
        <translation>أُلغي بعد %1 من %2 من المخطِّطات.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Done</source>
        <translation>تمّ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2 planners found a path.</source>
        <translation>وجد %1 من %2 من المخطِّطات مسارًا.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The map, start, goal or robot changed: the comparison is greyed until you Run again.</source>
        <translation>تغيّرت الخريطة أو البداية أو الهدف أو الروبوت: تبقى المقارنة باهتة حتى تشغّلها مجددًا.</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Cannot export %1: %2</source>
        <translation>تعذّر تصدير %1: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export Comparison Table</source>
        <translation>تصدير جدول المقارنة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV table (*.csv)</source>
        <translation>جدول CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export Comparison Figure</source>
        <translation>تصدير شكل المقارنة</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Compare planners</source>
        <translation>مقارنة المخطِّطات</translation>
    </message>
</context>
<context>
    <name>bd::CompareTableModel</name>
    <message>
        <location filename="../widgets/compare/compare_table_model.cpp" line="+39"/>
        <source>Out of date: the map, start, goal or robot changed since; run again</source>
        <translation>قديمة: تغيّرت الخريطة أو البداية أو الهدف أو الروبوت منذ ذلك الحين؛ شغّلها مجددًا</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Path length in map pixels, as the paper&apos;s tables give it</source>
        <translation>طول المسار ببكسلات الخريطة، كما تورده جداول البحث</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Planning time as the planner reported it (Result::totalMs): the median of the timed runs, each planner run once before them to warm up</source>
        <translation>زمن التخطيط كما أبلغ عنه المخطِّط (Result::totalMs): الوسيط للتشغيلات المقيسة، وقد شُغّل كل مخطِّط قبلها مرة للإحماء</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The fastest and the slowest of the timed runs</source>
        <translation>أسرع التشغيلات المقيسة وأبطؤها</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The least distance from the path to an obstacle, on the map as drawn</source>
        <translation>أقل مسافة بين المسار وأي عائق، على الخريطة كما رُسمت</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Waypoints where the heading changes</source>
        <translation>نقاط الطريق التي يتغيّر عندها الاتجاه</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading change per metre travelled, in radians: lower is smoother</source>
        <translation>تغيّر الاتجاه لكل متر مقطوع، بالراديان: القيمة الأدنى أكثر سلاسة</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Planner</source>
        <translation>المخطِّط</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>الحالة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length (px)</source>
        <translation>الطول (px)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time (ms)</source>
        <translation>الزمن (ms)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Range (ms)</source>
        <translation>المدى (ms)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clearance (m)</source>
        <translation>الخلوص (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turns</source>
        <translation>المنعطفات</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Smoothness (rad/m)</source>
        <translation>السلاسة (rad/m)</translation>
    </message>
</context>
<context>
    <name>bd::CompareViews</name>
    <message>
        <location filename="../widgets/compare/compare_views.cpp" line="+30"/>
        <source>Table</source>
        <translation>الجدول</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chart</source>
        <translation>الرسم البياني</translation>
    </message>
</context>
<context>
    <name>bd::EllipseTool</name>
    <message>
        <location filename="../widgets/tools/ellipse_tool.h" line="+15"/>
        <source>Ellipse</source>
        <translation>قطع ناقص</translation>
    </message>
</context>
<context>
    <name>bd::EraserTool</name>
    <message>
        <location filename="../widgets/tools/eraser_tool.h" line="+15"/>
        <source>Eraser</source>
        <translation>ممحاة</translation>
    </message>
</context>
<context>
    <name>bd::FieldView2D</name>
    <message>
        <location filename="../widgets/fieldview/field_view_2d.cpp" line="+123"/>
        <source>Pixel potential</source>
        <translation>الجهد لكل بكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block values at this step</source>
        <translation>قيم الكتل في هذه الخطوة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pixel potential: the potential at every pixel, before any fill.
Block values at this step: each block&apos;s value at the stepper&apos;s step (its mean before the fill, raised as the fill goes on), as the planner sees them.</source>
        <translation>الجهد لكل بكسل: الجهد عند كل بكسل، قبل أي ملء.
قيم الكتل في هذه الخطوة: قيمة كل كتلة عند خطوة المتحكم بالخطوات (متوسطها قبل الملء، وترتفع مع تقدم الملء)، كما يراها المخطِّط.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Linear</source>
        <translation>خطّي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clipped (95 %)</source>
        <translation>مقصوص (95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Logarithmic</source>
        <translation>لوغاريتمي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The ridges around obstacles are far higher than the bowl at the goal; clipping or a logarithmic scale keeps the bowl visible.</source>
        <translation>الحواف المحيطة بالعوائق أعلى بكثير من الحوض عند الهدف؛ القصّ أو المقياس اللوغاريتمي يُبقي الحوض مرئيًا.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Block grid</source>
        <translation>شبكة الكتل</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>x (px)</source>
        <translation>x (بكسل)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (بكسل)</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+318"/>
        <location line="+86"/>
        <source>potential</source>
        <translation>الجهد</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>(%1, %2)  block %3  %4</source>
        <translation>(%1، %2)  الكتلة %3  %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>(%1, %2)  %3</source>
        <translation>(%1، %2)  %3</translation>
    </message>
    <message>
        <location line="+213"/>
        <source>Field 2-D</source>
        <translation>الحقل ثنائي الأبعاد</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>block value</source>
        <translation>قيمة الكتلة</translation>
    </message>
</context>
<context>
    <name>bd::FieldView3D</name>
    <message>
        <location filename="../widgets/fieldview/field_view_3d.cpp" line="+115"/>
        <source>Raw potential</source>
        <translation>الجهد الخام</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block averages</source>
        <translation>متوسطات الكتل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Block values at this step</source>
        <translation>قيم الكتل في هذه الخطوة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Raw: the potential at every pixel.
Block averages: each block&apos;s mean before the fill.
Block values at this step: the block values at the stepper&apos;s step, as the planner sees them.</source>
        <translation>خام: الجهد عند كل بكسل.
متوسطات الكتل: متوسط كل كتلة قبل الملء.
قيم الكتل في هذه الخطوة: قيم الكتل عند خطوة المتحكم بالخطوات، كما يراها المخطِّط.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Linear</source>
        <translation>خطّي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clipped (95 %)</source>
        <translation>مقصوص (95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Logarithmic</source>
        <translation>لوغاريتمي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clamp the heights: the bumps on the obstacles dwarf the bowl around the goal.</source>
        <translation>قصّ الارتفاعات: النتوءات على العوائق تُقزِّم الحوض المحيط بالهدف.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+151"/>
        <source>Clamp %1 %</source>
        <translation>القصّ %1 %</translation>
    </message>
    <message>
        <location line="-149"/>
        <source>The 3-D view appears when this panel is shown.</source>
        <translation>يظهر العرض ثلاثي الأبعاد عند إظهار هذه اللوحة.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The 3-D view needs an OpenGL window; the &quot;%1&quot; platform has none. The 2-D view shows the same field.</source>
        <translation>يحتاج العرض ثلاثي الأبعاد إلى نافذة OpenGL، والمنصّة &quot;%1&quot; لا توفّرها. يعرض العرض ثنائي الأبعاد الحقل نفسه.</translation>
    </message>
    <message>
        <location line="+199"/>
        <source>The 3-D view has nothing to export without OpenGL (the &quot;%1&quot; platform).</source>
        <translation>لا شيء يصدّره العرض ثلاثي الأبعاد من دون OpenGL (المنصّة &quot;%1&quot;).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The 3-D view could not be rendered.</source>
        <translation>تعذّر تصيير العرض ثلاثي الأبعاد.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Field 3-D</source>
        <translation>الحقل ثلاثي الأبعاد</translation>
    </message>
    <message>
        <location line="+150"/>
        <source>x (px)</source>
        <translation>x (بكسل)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y (px)</source>
        <translation>y (بكسل)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>log10 value</source>
        <translation>القيمة (log10)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>block value</source>
        <translation>قيمة الكتلة</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>potential</source>
        <translation>الجهد</translation>
    </message>
</context>
<context>
    <name>bd::FillExplorer</name>
    <message>
        <location filename="../widgets/fieldview/fill_explorer.cpp" line="+74"/>
        <source>Blocks</source>
        <translation>الكتل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field 2-D</source>
        <translation>الحقل ثنائي الأبعاد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Field 3-D</source>
        <translation>الحقل ثلاثي الأبعاد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path construction</source>
        <translation>بناء المسار</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After the fill: the search for a point inside each block (the pack and its convergence), the Dijkstra detours and the shortcuts</source>
        <translation>بعد الردم: البحث عن نقطة داخل كل كتلة (القطيع وتقاربه)، وتحويلات دايكسترا، والاختصارات</translation>
    </message>
</context>
<context>
    <name>bd::FillExplorerDock</name>
    <message>
        <location filename="../widgets/fieldview/fill_explorer_dock.cpp" line="+11"/>
        <source>Fill</source>
        <translation>الردم</translation>
    </message>
</context>
<context>
    <name>bd::FillStepper</name>
    <message>
        <location filename="../widgets/fieldview/fill_stepper.cpp" line="+37"/>
        <source>First step: before the fill</source>
        <translation>الخطوة الأولى: قبل الردم</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step back</source>
        <translation>خطوة إلى الخلف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause</source>
        <translation>تشغيل / إيقاف مؤقت</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step forward</source>
        <translation>خطوة إلى الأمام</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last step: the filled field, or the finished path</source>
        <translation>الخطوة الأخيرة: الحقل بعد الردم، أو المسار المكتمل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous phase</source>
        <translation>المرحلة السابقة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Next phase: the filled field, the descent, the search in the blocks, the detours, the shortcuts</source>
        <translation>المرحلة التالية: الحقل المملوء، الانحدار، البحث داخل الكتل، الالتفافات، الاختصارات</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The step: 0 is the field before the fill; the fill&apos;s steps come first, then the path&apos;s construction (descent, the search in each block, detours, shortcuts).
Keys, wherever the focus is in this panel: Left / Right a step, Home / End the first / last, Page Up / Page Down the previous / next phase, Ctrl+Left / Ctrl+Right the previous / next block (past a search&apos;s rounds).</source>
        <translation>الخطوة: 0 هي الحقل قبل الملء؛ تأتي خطوات الملء أولًا، ثم بناء المسار (الانحدار، البحث في كل كتلة، الالتفافات، الاختصارات).
المفاتيح، أينما كان التركيز في هذه اللوحة: يسار / يمين خطوة، Home / End الأولى / الأخيرة، Page Up / Page Down المرحلة السابقة / التالية، Ctrl+يسار / Ctrl+يمين الكتلة السابقة / التالية (متجاوزًا جولات البحث).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>How fast Play walks through the steps</source>
        <translation>سرعة المرور على الخطوات عند التشغيل</translation>
    </message>
    <message>
        <location line="+217"/>
        <source>Path step %1 of %2: %3</source>
        <translation>خطوة المسار %1 من %2: %3</translation>
    </message>
    <message>
        <location line="-218"/>
        <source> steps/s</source>
        <translation> خطوة/ث</translation>
    </message>
</context>
<context>
    <name>bd::LineTool</name>
    <message>
        <location filename="../widgets/tools/line_tool.h" line="+15"/>
        <source>Line</source>
        <translation>خط</translation>
    </message>
</context>
<context>
    <name>bd::MainWindow</name>
    <message>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="+33"/>
        <source>Maps larger than %1 x %1 re-plan when you release the mouse; press F5 to plan.</source>
        <translation>الخرائط الأكبر من %1 × %1 يُعاد التخطيط فيها عند تحرير الفأرة؛ اضغط F5 للتخطيط.</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+194"/>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="+34"/>
        <source>Planning...</source>
        <translation>جارٍ التخطيط...</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_menus.cpp" line="+68"/>
        <location line="+125"/>
        <source>&amp;Plan</source>
        <translation>&amp;تخطيط</translation>
    </message>
    <message>
        <location line="-122"/>
        <source>&amp;Cancel</source>
        <translation>إ&amp;لغاء</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Live Mode</source>
        <translation>الوضع ال&amp;حيّ</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Plan a path from the start to the goal</source>
        <translation>خطّط مسارًا من البداية إلى الهدف</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the plan being made</source>
        <translation>أوقف التخطيط الجاري</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Re-plan while you drag the markers or draw</source>
        <translation>أعِد التخطيط أثناء سحب العلامات أو الرسم</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Save</source>
        <translation>&amp;حفظ</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;File</source>
        <translation>&amp;ملف</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;New Map...</source>
        <translation>خريطة &amp;جديدة...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open...</source>
        <translation>&amp;فتح...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>فُتح &amp;مؤخرًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Default Map</source>
        <translation>فتح الخريطة الا&amp;فتراضية</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open &amp;Example</source>
        <translation>فتح &amp;مثال</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save &amp;As...</source>
        <translation>حفظ &amp;باسم...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export &amp;Path...</source>
        <translation>تصدير ال&amp;مسار...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export &amp;Image...</source>
        <translation>تصدير ال&amp;صورة...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export &amp;View...</source>
        <translation>تصدير ال&amp;عرض...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export &amp;Animation...</source>
        <translation>&amp;تصدير رسم متحرك...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>&amp;خروج</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>&amp;تحرير</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Re&amp;size Map...</source>
        <translation>تغيير &amp;حجم الخريطة...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Clear Map</source>
        <translation>م&amp;سح الخريطة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Geodetic &amp;Datum...</source>
        <translation>ال&amp;مرجع الجيوديسي...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smaller Brush</source>
        <translation>فرشاة أصغر</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Larger Brush</source>
        <translation>فرشاة أكبر</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Tools</source>
        <translation>&amp;أدوات</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>&amp;عرض</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;In</source>
        <translation>ت&amp;كبير</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zoom &amp;Out</source>
        <translation>ت&amp;صغير</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit to Window</source>
        <translation>&amp;ملاءمة النافذة</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Actual Size (1:1)</source>
        <translation>الحجم ال&amp;فعلي (1:1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Pixel Grid</source>
        <translation>شبكة ال&amp;بكسلات</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the map&apos;s pixels as a grid when zoomed in</source>
        <translation>اعرض بكسلات الخريطة شبكةً عند التكبير</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Block Grid</source>
        <translation>شبكة ال&amp;كتل</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show the planner&apos;s blocks: the grid the field is averaged over</source>
        <translation>اعرض كتل المخطِّط: الشبكة التي يُحسب عليها متوسط الحقل</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Main</source>
        <translation>الشريط الرئيسي</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>&amp;Language</source>
        <translation>ال&amp;لغة</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>&amp;Undo</source>
        <translation>ت&amp;راجع</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&amp;Redo</source>
        <translation>إ&amp;عادة</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>System</source>
        <translation>النظام</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Help</source>
        <translation>م&amp;ساعدة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>اختصارات لوحة ال&amp;مفاتيح</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;About Bulldozer Studio</source>
        <translation>&amp;حول Bulldozer Studio</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_status.cpp" line="+89"/>
        <source>Zoom %L1%</source>
        <translation>التكبير %L1%</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+11"/>
        <source>Tools</source>
        <translation>الأدوات</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Parameters</source>
        <translation>المعاملات</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>History</source>
        <translation>السجلّ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;عند الفتح&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tracking</source>
        <translation>التتبّع</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_status.cpp" line="-41"/>
        <source>outside the map</source>
        <translation>خارج الخريطة</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>px (%L1, %L2)  world (%L3, %L4) m</source>
        <translation>بكسل (%L1، %L2)  العالم (%L3، %L4) م</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+6"/>
        <source>block %L1</source>
        <translation>الكتلة %L1</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>block %L1 (part node %L2)</source>
        <translation>الكتلة %L1 (عقدة الجزء %L2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> value %L1 (filled %L2)</source>
        <translation> القيمة %L1 (بعد الردم %L2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> value %L1</source>
        <translation> القيمة %L1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>  potential %L1</source>
        <translation>  الجهد %L1</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_planning.cpp" line="-28"/>
        <source>Re-plans take %1 ms: live mode now re-plans when you release the mouse (Ctrl+L turns it back on).</source>
        <translation>تستغرق إعادة التخطيط %1 مللي ثانية: صار الوضع المباشر يعيد التخطيط عند تحرير الفأرة (Ctrl+L يعيد تشغيله).</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window.cpp" line="+84"/>
        <source>Untitled</source>
        <translation>بلا عنوان</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_files.cpp" line="+67"/>
        <source>Still opening %1; try again when it is shown.</source>
        <translation>ما زال %1 قيد الفتح؛ حاول مجدّدًا عند ظهوره.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Opening %1...</source>
        <translation>جارٍ فتح %1...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot Open Map</source>
        <translation>تعذّر فتح الخريطة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot open %1:
%2</source>
        <translation>تعذّر فتح %1:
%2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Opened %1</source>
        <translation>فُتح %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opened %1; its robot &quot;%2&quot; is not a known robot: the robot in use is kept.</source>
        <translation>فُتح %1؛ روبوته «%2» ليس روبوتًا معروفًا: يبقى الروبوت المستخدم.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cannot Plan on This Map Yet</source>
        <translation>لا يمكن التخطيط على هذه الخريطة بعد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2
Move the start (S) or the goal (G) to a free place to plan.</source>
        <translation>%1: %2
انقل نقطة البداية (S) أو الهدف (G) إلى مكان حرّ للتخطيط.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The default map maps/map4.yaml was not found; showing an empty map.</source>
        <translation>لم يُعثر على الخريطة الافتراضية maps/map4.yaml؛ تُعرض خريطة فارغة.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot Save</source>
        <translation>تعذّر الحفظ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cannot save %1:
%2
The previous file, if any, is unchanged.</source>
        <translation>تعذّر حفظ %1:
%2
الملف السابق، إن وُجد، لم يتغيّر.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Saved %1</source>
        <translation>حُفظ %1</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Save Scenario</source>
        <translation>حفظ السيناريو</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scenario (*.yaml)</source>
        <translation>سيناريو (*.yaml)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open Map</source>
        <translation>فتح خريطة</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the new map</source>
        <translation>الخريطة الجديدة</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+6"/>
        <source>Cannot Export Path</source>
        <translation>تعذّر تصدير المسار</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>There is no planned path to export to %1.</source>
        <translation>لا يوجد مسار مخطَّط لتصديره إلى %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+11"/>
        <source>Cannot write %1:
%2</source>
        <translation>تعذّرت الكتابة في %1:
%2</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Exported the path to %1</source>
        <translation>صُدِّر المسار إلى %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot Export Image</source>
        <translation>تعذّر تصدير الصورة</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported the image to %1</source>
        <translation>صُدِّرت الصورة إلى %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export Path</source>
        <translation>تصدير المسار</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV, pixels (*.csv);;nav_msgs/Path JSON (*.json);;nav_msgs/Path YAML (*.yaml);;QGroundControl plan (*.plan);;Mission Planner waypoints (*.waypoints)</source>
        <translation>CSV، بالبكسل (*.csv);;nav_msgs/Path JSON (*.json);;nav_msgs/Path YAML (*.yaml);;خطة QGroundControl (*.plan);;نقاط طريق Mission Planner (*.waypoints)</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Export Image</source>
        <translation>تصدير الصورة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)</source>
        <translation>صورة PNG (*.png);;رسم SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>New Map</source>
        <translation>خريطة جديدة</translation>
    </message>
    <message>
        <location line="+12"/>
        <source> m/px</source>
        <translation> م/بكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+24"/>
        <source>Width (px)</source>
        <translation>العرض (بكسل)</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+24"/>
        <source>Height (px)</source>
        <translation>الارتفاع (بكسل)</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Resolution</source>
        <translation>الدقّة</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Resize Map</source>
        <translation>تغيير حجم الخريطة</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Geodetic Datum</source>
        <translation>المرجع الجيوديسي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The map has no place on the Earth</source>
        <translation>ليس للخريطة موقع على الأرض</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The compass bearing of the map&apos;s up (+y) axis, clockwise from true north</source>
        <translation>اتجاه البوصلة لمحور الخريطة العلوي (+y)، في اتجاه عقارب الساعة من الشمال الحقيقي</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Latitude of the world origin</source>
        <translation>خط عرض نقطة أصل العالم</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longitude of the world origin</source>
        <translation>خط طول نقطة أصل العالم</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heading of the map&apos;s up axis</source>
        <translation>اتجاه محور الخريطة العلوي</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>New size</source>
        <translation>الحجم الجديد</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Map Too Large</source>
        <translation>الخريطة كبيرة جدًا</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Clear Recent Files</source>
        <translation>مسح قائمة الملفات الأخيرة</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_recovery.cpp" line="+50"/>
        <source>Autosave failed: %1</source>
        <translation>فشل الحفظ التلقائي: %1</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Cannot Restore</source>
        <translation>تعذّرت الاستعادة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot restore %1:
%2</source>
        <translation>تعذّرت استعادة %1:
%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Restored the autosaved work; save it to keep it.</source>
        <translation>استُعيد العمل المحفوظ تلقائيًا؛ احفظه للاحتفاظ به.</translation>
    </message>
    <message>
        <location filename="../widgets/mainwindow/main_window_robot.cpp" line="+43"/>
        <source>Robot</source>
        <translation>الروبوت</translation>
    </message>
    <message>
        <location line="+98"/>
        <source>The path was planned for a point robot; a real robot needs its footprint (Parameters &gt; Robot). Send anyway?</source>
        <translation>خُطِّط المسار لروبوت نقطي؛ والروبوت الحقيقي يحتاج إلى حساب بصمته (المعاملات &gt; الروبوت). هل تريد الإرسال على أي حال؟</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The robot (%1) covers a circle of radius %2 m, but the path was planned for a robot radius of %3 m: it may lead the robot closer to obstacles than it fits. Plan again (F5) or send the path anyway?</source>
        <translation>يغطّي الروبوت (%1) دائرة نصف قطرها %2 م، لكن المسار خُطِّط لروبوت نصف قطره %3 م: قد يقود الروبوتَ إلى مسافة من العوائق أقرب ممّا يتّسع له. هل تريد إعادة التخطيط (F5) أم إرسال المسار على أي حال؟</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Not sent: there is no planned path. Plan one first (F5).</source>
        <translation>لم يُرسَل: لا يوجد مسار مخطَّط. خطّط مسارًا أولًا (F5).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not sent: no robot online. Connect first.</source>
        <translation>لم يُرسَل: لا يوجد روبوت متّصل. اتّصل أولًا.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Check the Robot&apos;s Footprint</source>
        <translation>تحقّق من بصمة الروبوت</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Send Anyway</source>
        <translation>أرسل على أي حال</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not sent: the path was not planned for the robot&apos;s footprint.</source>
        <translation>لم يُرسَل: لم يُخطَّط المسار لبصمة الروبوت.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Not sent: %1 takes latitude / longitude waypoints, and this map has no geodetic datum. Give the map its place on the Earth (Edit &gt; Geodetic Datum...) first.</source>
        <translation>لم يُرسَل: يأخذ %1 نقاط الطريق بخط العرض / خط الطول، وليس لهذه الخريطة مرجع جيوديسي. حدّد للخريطة موقعها على الأرض (تحرير &gt; المرجع الجيوديسي...) أولًا.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Start cancelled: the robot stays where it is.</source>
        <translation>أُلغي البدء: يبقى الروبوت في مكانه.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not re-planned: the robot has not reported where it is.</source>
        <translation>لم يُعَد التخطيط: لم يُبلغ الروبوت عن موضعه.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not re-planned: the robot stands outside the map.</source>
        <translation>لم يُعَد التخطيط: يقف الروبوت خارج الخريطة.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-planning from the robot&apos;s position (%1, %2)</source>
        <translation>جارٍ إعادة التخطيط من موضع الروبوت (%1، %2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Re-planning from the robot&apos;s position failed: the robot stays.</source>
        <translation>فشلت إعادة التخطيط من موضع الروبوت: يبقى الروبوت في مكانه.</translation>
    </message>
</context>
<context>
    <name>bd::MapCanvas</name>
    <message>
        <location filename="../widgets/canvas/map_canvas_painting.cpp" line="+240"/>
        <source>Plan cancelled</source>
        <translation>أُلغي التخطيط</translation>
    </message>
</context>
<context>
    <name>bd::MarkerTool</name>
    <message>
        <location filename="../widgets/tools/marker_tool.h" line="+16"/>
        <source>Start</source>
        <translation>البداية</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Goal</source>
        <translation>الهدف</translation>
    </message>
</context>
<context>
    <name>bd::ParametersPanel</name>
    <message>
        <location filename="../widgets/panels/parameters_panel.cpp" line="+73"/>
        <source>Planner</source>
        <translation>المخطِّط</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Robot</source>
        <translation>الروبوت</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point (the paper)</source>
        <translation>نقطة (كما في البحث)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pioneer 3-DX</source>
        <translation>Pioneer 3-DX</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Custom</source>
        <translation>مخصّص</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The robot the path is planned and tracked for: its radius and the clearance kept beyond it (Custom: set robot-radius and clearance)</source>
        <translation>الروبوت الذي يُخطَّط المسار ويُتتبَّع له: نصف قطره والخلوص المحفوظ حوله (مخصّص: اضبط robot-radius وclearance)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset to Defaults</source>
        <translation>استعادة القيم الافتراضية</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>No planner is available.</source>
        <translation>لا يتوفّر أي مخطِّط.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This planner has no parameters.</source>
        <translation>لا توجد معاملات لهذا المخطِّط.</translation>
    </message>
</context>
<context>
    <name>bd::PlanProgressBar</name>
    <message>
        <location filename="../widgets/planning/plan_progress_bar.cpp" line="+29"/>
        <source>Planning...</source>
        <translation>جارٍ التخطيط...</translation>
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
        <translation>مضلّع</translation>
    </message>
</context>
<context>
    <name>bd::RectangleTool</name>
    <message>
        <location filename="../widgets/tools/rectangle_tool.h" line="+15"/>
        <source>Rectangle</source>
        <translation>مستطيل</translation>
    </message>
</context>
<context>
    <name>bd::RobotPanel</name>
    <message>
        <location filename="../widgets/robot/robot_panel.cpp" line="+63"/>
        <source>Emergency Stop</source>
        <translation>إيقاف طارئ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the robot&apos;s wheels at once (Ctrl+Space or Pause): MAV_CMD_COMPONENT_ARM_DISARM, forced</source>
        <translation>أوقف عجلات الروبوت فورًا (Ctrl+Space أو Pause): الأمر MAV_CMD_COMPONENT_ARM_DISARM، قسريًا</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Log</source>
        <translation>السجلّ</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Signing key</source>
        <translation>مفتاح التوقيع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none (unsigned)</source>
        <translation>لا شيء (غير موقَّع)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A MAVLink 2 signing key file (bulldozer key new FILE): the link is signed with it and only frames signed with it are accepted</source>
        <translation>ملف مفتاح توقيع MAVLink 2 ‏(bulldozer key new FILE): يُوقَّع الاتصال به ولا تُقبل إلا الإطارات الموقَّعة به</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+42"/>
        <source>Choose the signing key file</source>
        <translation>اختيار ملف مفتاح التوقيع</translation>
    </message>
    <message>
        <location line="-41"/>
        <source>Link</source>
        <translation>الاتصال</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial</source>
        <translation>تسلسلي</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>UDP</source>
        <translation>UDP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TCP</source>
        <translation>TCP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh</source>
        <translation>تحديث</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Look for serial ports again</source>
        <translation>ابحث عن المنافذ التسلسلية مجدّدًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>host:port this workstation listens on; the robot sends to it</source>
        <translation>host:port الذي تستمع عليه محطة العمل هذه؛ يرسل الروبوت إليه</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>host:port the robot or simulator listens on; this workstation connects to it (ArduPilot SITL: 127.0.0.1:5760)</source>
        <translation>host:port الذي يستمع عليه الروبوت أو المحاكي؛ تتصل محطة العمل هذه به (ArduPilot SITL: 127.0.0.1:5760)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The document&apos;s robot (Parameters &gt; Robot): the path is planned for its footprint and checked against it before it is sent</source>
        <translation>روبوت المستند (المعاملات &gt; الروبوت): يُخطَّط المسار لبصمته ويُتحقَّق منه قبل الإرسال</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change...</source>
        <translation>تغيير...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Choose the robot in the Parameters panel</source>
        <translation>اختر الروبوت في لوحة المعاملات</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connect</source>
        <translation>اتّصال</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disconnect</source>
        <translation>قطع الاتصال</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Baud</source>
        <translation>معدّل الباود</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Status</source>
        <translation>الحالة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>State</source>
        <translation>الوضع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heartbeat</source>
        <translation>نبضة الحياة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames lost</source>
        <translation>الإطارات المفقودة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bytes in / out</source>
        <translation>البايتات الواردة / الصادرة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bad CRC</source>
        <translation>أخطاء CRC</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+48"/>
        <source>Mission</source>
        <translation>المهمّة</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Vehicle</source>
        <translation>المركبة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected frames</source>
        <translation>الإطارات المرفوضة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames dropped by MAVLink 2 signing: unsigned, signed with another key, or replayed</source>
        <translation>إطارات أسقطها توقيع MAVLink 2: غير موقّعة، أو موقّعة بمفتاح آخر، أو مُعادة</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Send Path</source>
        <translation>إرسال المسار</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Upload the planned path to the robot (MAVLink mission upload)</source>
        <translation>ارفع المسار المخطَّط إلى الروبوت (رفع مهمّة MAVLink)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel the upload: the robot keeps its previous path</source>
        <translation>ألغِ الرفع: يحتفظ الروبوت بمساره السابق</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+185"/>
        <source>%v / %m acknowledged</source>
        <translation>أُكِّد %v من %m</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel.cpp" line="+2"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+76"/>
        <source>Start</source>
        <translation>بدء</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+2"/>
        <source>Pause</source>
        <translation>إيقاف مؤقت</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+1"/>
        <source>Continue</source>
        <translation>متابعة</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+1"/>
        <source>Stop</source>
        <translation>إيقاف</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brake, hold, and end the mission</source>
        <translation>افرمل، وثبّت، وأنهِ المهمّة</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="-138"/>
        <source>Waypoint %1 reached</source>
        <translation>بلغ الروبوت نقطة الطريق %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>The robot says: %1</source>
        <translation>يقول الروبوت: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Choose a serial port.</source>
        <translation>اختر منفذًا تسلسليًا.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&apos;%1&apos; is not a UDP address: write host:port, e.g. 127.0.0.1:14550</source>
        <translation>‏&apos;%1&apos; ليس عنوان UDP: اكتب host:port، مثل 127.0.0.1:14550</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&apos;%1&apos; is not a TCP address: write host:port, e.g. 127.0.0.1:5760</source>
        <translation>‏&apos;%1&apos; ليس عنوان TCP: اكتب host:port، مثل 127.0.0.1:5760</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Robot: %1</source>
        <translation>الروبوت: %1</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>No path sent</source>
        <translation>لم يُرسَل أي مسار</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current waypoint: %L1 of %L2</source>
        <translation>نقطة الطريق الحالية: %L1 من %L2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No mission running</source>
        <translation>لا توجد مهمّة قيد التنفيذ</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Disconnected</source>
        <translation>غير متّصل</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connecting...</source>
        <translation>جارٍ الاتصال...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Waiting for the robot&apos;s heartbeat</source>
        <translation>بانتظار نبضة حياة الروبوت</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Online</source>
        <translation>متّصل</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="+86"/>
        <source>Link lost</source>
        <translation>انقطع الاتصال</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Link lost: %1</source>
        <translation>انقطع الاتصال: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the device is gone</source>
        <translation>اختفى الجهاز</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Link lost: no heartbeat from the robot</source>
        <translation>انقطع الاتصال: لا نبضة حياة من الروبوت</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot connect: %1</source>
        <translation>تعذّر الاتصال: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>none yet</source>
        <translation>لا شيء بعد</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%L1 s ago</source>
        <translation>قبل %L1 ث</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%L1 signed (no signing key set)</source>
        <translation>%L1 موقّعة (لم يُضبط مفتاح توقيع)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%L1 (unsigned %L2, bad signature %L3, replayed %L4)</source>
        <translation>%L1 (غير موقّعة %L2، توقيع خاطئ %L3، مُعادة %L4)</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_mission.cpp" line="-131"/>
        <source>Not sent: no robot online. Connect first.</source>
        <translation>لم يُرسَل: لا يوجد روبوت متّصل. اتّصل أولًا.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not sent: an upload is still running.</source>
        <translation>لم يُرسَل: ما زال رفعٌ قيد التنفيذ.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sending a path of %1 waypoints</source>
        <translation>جارٍ إرسال مسار من %1 نقطة طريق</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The robot holds the path: %1</source>
        <translation>يحتفظ الروبوت بالمسار: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Upload failed: %1</source>
        <translation>فشل الرفع: %1</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>%1 done: %2</source>
        <translation>تمّ %1: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>Upload failed: %1. The robot keeps its previous path.</source>
        <translation>فشل الرفع: %1. يحتفظ الروبوت بمساره السابق.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Send</source>
        <translation>إرسال</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resume</source>
        <translation>استئناف</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 requested</source>
        <translation>طُلب %1</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Emergency stop</source>
        <translation>إيقاف طارئ</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>%1 failed: %2</source>
        <translation>فشل %1: %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>No mission</source>
        <translation>لا مهمّة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uploading</source>
        <translation>جارٍ الرفع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ready: press Start</source>
        <translation>جاهزة: اضغط بدء</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Running</source>
        <translation>قيد التنفيذ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paused</source>
        <translation>متوقّفة مؤقتًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Holding (stopped)</source>
        <translation>تثبيت الموضع (متوقّفة)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Emergency-stopped</source>
        <translation>أُوقفت إيقافًا طارئًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Done</source>
        <translation>مكتملة</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not connected</source>
        <translation>غير متّصل</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>none</source>
        <translation>لا شيء</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>generic</source>
        <translation>عام</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, %2, %3</source>
        <translation>%1، %2، %3</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>armed</source>
        <translation>المحرّكات مُفعَّلة</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>disarmed</source>
        <translation>المحرّكات مُعطَّلة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>: FAILSAFE</source>
        <translation>: وضع الأمان (FAILSAFE)</translation>
    </message>
    <message>
        <location filename="../widgets/robot/robot_panel_link.cpp" line="+76"/>
        <source>Not connected: %1</source>
        <translation>غير متصل: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connecting to %1</source>
        <translation>جارٍ الاتصال بـ %1</translation>
    </message>
</context>
<context>
    <name>bd::ShortcutsDialog</name>
    <message>
        <location filename="../widgets/mainwindow/shortcuts_dialog.cpp" line="+28"/>
        <source>Draw with the tool (Brush: obstacles; Eraser: free)</source>
        <translation>ارسم بالأداة (الفرشاة: عوائق؛ الممحاة: فراغ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left drag</source>
        <translation>سحب بالزر الأيسر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw the other state (Brush: free; Eraser: obstacles)</source>
        <translation>ارسم الحالة الأخرى (الفرشاة: فراغ؛ الممحاة: عوائق)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right drag</source>
        <translation>سحب بالزر الأيمن</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A square, a circle, a line in 45 degree steps</source>
        <translation>مربّع، أو دائرة، أو خط بخطوات من 45 درجة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shift + drag</source>
        <translation>Shift + سحب</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the start or the goal (any tool)</source>
        <translation>انقل البداية أو الهدف (أي أداة)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag S or G</source>
        <translation>اسحب S أو G</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan the map</source>
        <translation>حرّك الخريطة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Middle drag, or Space + left drag</source>
        <translation>سحب بالزر الأوسط، أو مسافة + سحب بالزر الأيسر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom at the cursor</source>
        <translation>التكبير عند المؤشر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl + wheel</source>
        <translation>Ctrl + عجلة الفأرة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scroll up and down, or sideways</source>
        <translation>التمرير لأعلى ولأسفل أو جانبيًا</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel, Shift + wheel</source>
        <translation>عجلة الفأرة، Shift + عجلة الفأرة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon: add a corner, close the polygon</source>
        <translation>المضلّع: أضف رأسًا، أغلق المضلّع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click; double-click or Enter</source>
        <translation>نقرة؛ نقرة مزدوجة أو Enter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Polygon: remove the last corner, drop the polygon</source>
        <translation>المضلّع: احذف آخر رأس، تخلَّ عن المضلّع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Backspace; Esc</source>
        <translation>Backspace؛ Esc</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: first step, last step</source>
        <translation>مُتصفِّح الخطوات: الخطوة الأولى، الخطوة الأخيرة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home, End</source>
        <translation>Home، End</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: step back, step forward</source>
        <translation>مُتصفِّح الخطوات: خطوة للخلف، خطوة للأمام</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left, Right</source>
        <translation>يسار، يمين</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: previous phase, next phase</source>
        <translation>مُتصفِّح الخطوات: المرحلة السابقة، المرحلة التالية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Page Up, Page Down</source>
        <translation>Page Up، Page Down</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: previous block, next block</source>
        <translation>مُتصفِّح الخطوات: الكتلة السابقة، الكتلة التالية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl + Left, Ctrl + Right</source>
        <translation>Ctrl + يسار، Ctrl + يمين</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fill stepper: play or pause</source>
        <translation>مُتصفِّح الخطوات: تشغيل أو إيقاف مؤقت</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Space</source>
        <translation>مسافة</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Keyboard Shortcuts</source>
        <translation>اختصارات لوحة المفاتيح</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Action</source>
        <translation>الإجراء</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>المفاتيح</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The mouse on the map, the Polygon tool, the Fill stepper</source>
        <translation>الفأرة على الخريطة، وأداة المضلّع، ومُتصفِّح خطوات الردم</translation>
    </message>
</context>
<context>
    <name>bd::ToolsPanel</name>
    <message>
        <location filename="../widgets/panels/tools_panel.cpp" line="+36"/>
        <source> px</source>
        <translation> بكسل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of the brush, eraser and line tools ([ and ] change it)</source>
        <translation>عرض الفرشاة والممحاة وأداة الخط (يغيّره المفتاحان [ و ])</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brush size</source>
        <translation>حجم الفرشاة</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Left button: obstacle. Right button: free.
Drag S and G with any tool.
Space+drag or middle button: pan.</source>
        <translation>الزر الأيسر: عائق. الزر الأيمن: فراغ.
اسحب S وG بأي أداة.
المسافة مع السحب أو الزر الأوسط: تحريك العرض.</translation>
    </message>
</context>
<context>
    <name>bd::TrackingPanel</name>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="+45"/>
        <source>Robot and controller</source>
        <translation>الروبوت والمتحكّم</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Robot profile: speed, turn rate and acceleration limits</source>
        <translation>ملف تعريف الروبوت: حدود السرعة ومعدّل الدوران والتسارع</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot</source>
        <translation>الروبوت</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Desired speed v_d on straight stretches (m/s)</source>
        <translation>السرعة المرغوبة v_d على المقاطع المستقيمة (م/ث)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>v_d</source>
        <translation>v_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k1: gain on the along-track error (1/s)</source>
        <translation>k1: كسب الخطأ الطولي على المسار (1/ث)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k2: gain on the cross-track error (1/m^2)</source>
        <translation>k2: كسب الخطأ العرضي عن المسار (1/م^2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>k3: gain on the heading error (1/m)</source>
        <translation>k3: كسب خطأ الاتجاه (1/م)</translation>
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
        <translation>الإزاحة الابتدائية في x (م)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial offset in y (m)</source>
        <translation>الإزاحة الابتدائية في y (م)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial heading offset (rad)</source>
        <translation>إزاحة الاتجاه الابتدائية (راديان)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Offset x</source>
        <translation>الإزاحة x</translation>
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
        <translation>ضجيج العملية على v وw، الانحراف المعياري لكل خطوة</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Noise</source>
        <translation>الضجيج</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Seed</source>
        <translation>البذرة</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Seed of the process noise</source>
        <translation>بذرة ضجيج العملية</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run</source>
        <translation>تشغيل</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export plot…</source>
        <translation>تصدير الرسم البياني…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export log…</source>
        <translation>تصدير السجلّ…</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Errors</source>
        <translation>الأخطاء</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tracking errors of the last run: maximum, mean absolute, root mean square and final</source>
        <translation>أخطاء التتبّع في آخر تشغيل: القيمة العظمى، ومتوسط القيمة المطلقة، والجذر التربيعي لمتوسط المربعات، والقيمة النهائية</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+92"/>
        <source>X (m)</source>
        <translation>X (م)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+0"/>
        <source>Y (m)</source>
        <translation>Y (م)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+1"/>
        <source>θ (rad)</source>
        <translation>θ (راديان)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+2"/>
        <source>t (s)</source>
        <translation>t (ث)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>error </source>
        <translation>خطأ </translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="-11"/>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+5"/>
        <source>reference</source>
        <translation>المرجع</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+2"/>
        <source>robot</source>
        <translation>الروبوت</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error</source>
        <translation>الخطأ</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>v (m/s)</source>
        <translation>v (م/ث)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ω (rad/s)</source>
        <translation>ω (راديان/ث)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>reference v_d</source>
        <translation>المرجع v_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>command v</source>
        <translation>الأمر v</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reference ω_d</source>
        <translation>المرجع ω_d</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>command ω</source>
        <translation>الأمر ω</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>limit</source>
        <translation>الحدّ</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>x (px)</source>
        <translation>x (بكسل)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y (px)</source>
        <translation>y (بكسل)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel.cpp" line="+1"/>
        <source>driven</source>
        <translation>المسار المُنفَّذ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>robot on the link</source>
        <translation>الروبوت عبر الاتصال</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../widgets/tracking/tracking_panel_run.cpp" line="+74"/>
        <location line="+12"/>
        <source>Tracking</source>
        <translation>التتبّع</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Commands</source>
        <translation>الأوامر</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trajectory</source>
        <translation>المسار الحركي</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Max abs.</source>
        <translation>أقصى قيمة مطلقة</translation>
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
        <translation>النهائي</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Position (m)</source>
        <translation>الموضع (م)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cross-track (m)</source>
        <translation>الانحراف العرضي (م)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+30"/>
        <source>Set a path, then Run.</source>
        <translation>حدّد مسارًا، ثم اضغط «تشغيل».</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Path of %L1 points ready: press Run.</source>
        <translation>المسار المكوّن من %L1 نقطة جاهز: اضغط «تشغيل».</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_run.cpp" line="-43"/>
        <location line="+10"/>
        <location line="+33"/>
        <source>There is no path to follow: plan one first.</source>
        <translation>لا يوجد مسار لتتبّعه: خطّط مسارًا أولًا.</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Simulating the robot along the path...</source>
        <translation>جارٍ محاكاة الروبوت على طول المسار...</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_figures.cpp" line="+125"/>
        <source>%1: reference %2 m in %3 s; completion %4 s%5. Gains %6, %7, %8.</source>
        <translation>%1: المرجع %2 م في %3 ث؛ الإنجاز في %4 ث%5. الكسوب %6، %7، %8.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (did not reach the goal tolerance)</source>
        <translation> (لم يبلغ حدّ السماح عند الهدف)</translation>
    </message>
    <message>
        <location filename="../widgets/tracking/tracking_panel_export.cpp" line="+21"/>
        <location line="+25"/>
        <source>Nothing to export: run the tracking first.</source>
        <translation>لا شيء لتصديره: شغّل التتبّع أولًا.</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>%1: choose a .png or .pdf file name</source>
        <translation>%1: اختر اسم ملف ينتهي بـ ‎.png‎ أو ‎.pdf‎</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+5"/>
        <source>%1: cannot be written</source>
        <translation>%1: تتعذّر الكتابة فيه</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: cannot be written (%2)</source>
        <translation>%1: تتعذّر الكتابة فيه (%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+6"/>
        <source>Export plot</source>
        <translation>تصدير الرسم البياني</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>PNG image (*.png);;PDF (*.pdf)</source>
        <translation>صورة PNG (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+5"/>
        <source>Export log</source>
        <translation>تصدير السجلّ</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
</context>
</TS>
