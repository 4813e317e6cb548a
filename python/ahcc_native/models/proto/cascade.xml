<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>15</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>7</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.5362374</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 0.1745409071445465</internalNodes>
          <leafValues>-0.3951534628868103 0.6643128991127014</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.05280676856637001</internalNodes>
          <leafValues>-0.28841346502304077 0.5739659667015076</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.09750315546989441</internalNodes>
          <leafValues>-0.12912793457508087 0.6761574745178223</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.02376101166009903</internalNodes>
          <leafValues>0.6820383071899414 -0.18663662672042847</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.0027708918787539005</internalNodes>
          <leafValues>-0.7207248210906982 0.13605275750160217</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.05729120224714279</internalNodes>
          <leafValues>0.41395601630210876 -0.20884613692760468</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.002638718578964472</internalNodes>
          <leafValues>0.12306662648916245 -0.6808498501777649</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0038732041139155626</internalNodes>
          <leafValues>0.059911854565143585 -0.7582880258560181</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.003969030454754829</internalNodes>
          <leafValues>-0.7887625098228455 0.062391821295022964</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.04391426220536232</internalNodes>
          <leafValues>-0.18212978541851044 0.315812349319458</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0011817717459052801</internalNodes>
          <leafValues>-0.4222131073474884 0.11993207782506943</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.13538040220737457</internalNodes>
          <leafValues>-0.1261133849620819 0.3914684057235718</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.058684442192316055</internalNodes>
          <leafValues>-0.12157341092824936 0.4479826092720032</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.004866293165832758</internalNodes>
          <leafValues>0.0814819484949112 -0.635162353515625</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00045507849426940084</internalNodes>
          <leafValues>-0.5476924180984497 0.06116490066051483</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.4422606</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 52 -0.04946035146713257</internalNodes>
          <leafValues>0.5427501797676086 -0.39022234082221985</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.06739415228366852</internalNodes>
          <leafValues>-0.2647031247615814 0.46933862566947937</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.10989706218242645</internalNodes>
          <leafValues>0.6923806071281433 -0.14281436800956726</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.13906066119670868</internalNodes>
          <leafValues>-0.1475794017314911 0.6501264572143555</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.012262247502803802</internalNodes>
          <leafValues>-0.1504971981048584 0.4796930253505707</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.002751830732449889</internalNodes>
          <leafValues>-0.49732184410095215 0.1216726303100586</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.019615065306425095</internalNodes>
          <leafValues>0.33379805088043213 -0.14326633512973785</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.002300581429153681</internalNodes>
          <leafValues>-0.5976208448410034 0.08372361958026886</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.3336624205112457</internalNodes>
          <leafValues>0.6301459074020386 -0.07462424039840698</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.007220063824206591</internalNodes>
          <leafValues>-0.5241848230361938 0.08100178837776184</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0667073056101799</internalNodes>
          <leafValues>0.3187834620475769 -0.12339761853218079</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.06068037450313568</internalNodes>
          <leafValues>-0.13702866435050964 0.3422626554965973</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.0006546822260133922</internalNodes>
          <leafValues>0.06273503601551056 -0.5922032594680786</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.025135207921266556</internalNodes>
          <leafValues>-0.1583426594734192 0.21061971783638</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.00046834698878228664</internalNodes>
          <leafValues>0.09264617413282394 -0.3186086118221283</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.4090923</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 52 -0.0705980658531189</internalNodes>
          <leafValues>0.5658770203590393 -0.3173917829990387</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.059800632297992706</internalNodes>
          <leafValues>-0.2561895251274109 0.42232128977775574</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.2694013714790344</internalNodes>
          <leafValues>-0.1602458953857422 0.6971017718315125</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.10619768500328064</internalNodes>
          <leafValues>0.6102654337882996 -0.10357309132814407</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.015606163069605827</internalNodes>
          <leafValues>0.41846761107444763 -0.2004397064447403</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.06893660128116608</internalNodes>
          <leafValues>-0.14840646088123322 0.3789026141166687</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0032437588088214397</internalNodes>
          <leafValues>0.06641171127557755 -0.61602383852005</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0007495270692743361</internalNodes>
          <leafValues>0.06596389412879944 -0.5054121017456055</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.028136610984802246</internalNodes>
          <leafValues>-0.10668584704399109 0.32291027903556824</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.10485883802175522</internalNodes>
          <leafValues>0.3403071165084839 -0.11426637321710587</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.05920329689979553</internalNodes>
          <leafValues>-0.07035854458808899 0.47768160700798035</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.055216409265995026</internalNodes>
          <leafValues>0.36414238810539246 -0.10286907851696014</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.003951613791286945</internalNodes>
          <leafValues>-0.7052281498908997 0.050952065736055374</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00747643643990159</internalNodes>
          <leafValues>0.0642930269241333 -0.457438200712204</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.11253313720226288</internalNodes>
          <leafValues>-0.07618676871061325 0.44405868649482727</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.4054174</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 52 -0.06368561089038849</internalNodes>
          <leafValues>0.5074017643928528 -0.33217567205429077</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.029757589101791382</internalNodes>
          <leafValues>-0.24504591524600983 0.45909082889556885</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.29665130376815796</internalNodes>
          <leafValues>-0.09964682161808014 0.6459009647369385</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.02815406769514084</internalNodes>
          <leafValues>0.5120381712913513 -0.17981168627738953</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.02239566668868065</internalNodes>
          <leafValues>0.41393792629241943 -0.13694240152835846</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.10925672203302383</internalNodes>
          <leafValues>-0.0928550660610199 0.48137739300727844</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.14839641749858856</internalNodes>
          <leafValues>-0.1340780109167099 0.277384489774704</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.0646962895989418</internalNodes>
          <leafValues>-0.10521067678928375 0.4212671220302582</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.007502521853893995</internalNodes>
          <leafValues>-0.4832778573036194 0.08321257680654526</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.00900337751954794</internalNodes>
          <leafValues>0.07752260565757751 -0.44595596194267273</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.005662459414452314</internalNodes>
          <leafValues>0.05701243132352829 -0.5151074528694153</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.05729443579912186</internalNodes>
          <leafValues>0.3307677209377289 -0.08971112966537476</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.013692892156541348</internalNodes>
          <leafValues>0.274067223072052 -0.13396912813186646</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.026501119136810303</internalNodes>
          <leafValues>-0.11587058752775192 0.27603673934936523</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.01523999497294426</internalNodes>
          <leafValues>0.08789411187171936 -0.39789310097694397</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.5285525</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 0.11458723247051239</internalNodes>
          <leafValues>-0.40535789728164673 0.41090646386146545</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.04750073701143265</internalNodes>
          <leafValues>-0.3001071512699127 0.41602715849876404</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.017880503088235855</internalNodes>
          <leafValues>0.3236287832260132 -0.2511309087276459</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.09505730867385864</internalNodes>
          <leafValues>0.4956573247909546 -0.1491212695837021</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.27517062425613403</internalNodes>
          <leafValues>-0.13056975603103638 0.6347818374633789</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.016942733898758888</internalNodes>
          <leafValues>-0.14313951134681702 0.34548136591911316</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.026338670402765274</internalNodes>
          <leafValues>-0.16845521330833435 0.2494593858718872</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.0027516912668943405</internalNodes>
          <leafValues>0.07372018694877625 -0.5814679265022278</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.002752672415226698</internalNodes>
          <leafValues>-0.5779849290847778 0.06653682887554169</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.02182190865278244</internalNodes>
          <leafValues>0.3396471440792084 -0.12195763736963272</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.02734553813934326</internalNodes>
          <leafValues>-0.14448028802871704 0.34029093384742737</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.029457729309797287</internalNodes>
          <leafValues>-0.09087270498275757 0.39249280095100403</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.033622413873672485</internalNodes>
          <leafValues>-0.1342128962278366 0.3007405996322632</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0020704399794340134</internalNodes>
          <leafValues>-0.5994969010353088 0.05650455504655838</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0035184239968657494</internalNodes>
          <leafValues>-0.17058010399341583 0.17964041233062744</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.37838</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 -0.03113017976284027</internalNodes>
          <leafValues>0.41893523931503296 -0.2828567624092102</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.06623664498329163</internalNodes>
          <leafValues>-0.27153053879737854 0.3715377449989319</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.2706248164176941</internalNodes>
          <leafValues>-0.13470709323883057 0.5627715587615967</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.1038762554526329</internalNodes>
          <leafValues>0.4155395030975342 -0.15650451183319092</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.16111886501312256</internalNodes>
          <leafValues>-0.12005018442869186 0.4316491186618805</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.010308686643838882</internalNodes>
          <leafValues>-0.16434353590011597 0.3689676523208618</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0007092731539160013</internalNodes>
          <leafValues>0.05784507468342781 -0.6407808661460876</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.02864924818277359</internalNodes>
          <leafValues>-0.6468755006790161 0.04419204592704773</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.02461317554116249</internalNodes>
          <leafValues>-0.10629665106534958 0.33379653096199036</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.04959528148174286</internalNodes>
          <leafValues>-0.11788386851549149 0.328644722700119</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.011936157941818237</internalNodes>
          <leafValues>0.2953574061393738 -0.13463899493217468</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.008141309022903442</internalNodes>
          <leafValues>-0.4902861714363098 0.0733245238661766</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.002855201018974185</internalNodes>
          <leafValues>-0.5551114082336426 0.05817947909235954</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.3123270869255066</internalNodes>
          <leafValues>0.5681078433990479 -0.05951014161109924</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0028923414647579193</internalNodes>
          <leafValues>0.060018688440322876 -0.5644382834434509</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.4147631</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 46 -0.09953644871711731</internalNodes>
          <leafValues>0.40897926688194275 -0.3179579973220825</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.05907835066318512</internalNodes>
          <leafValues>-0.21666072309017181 0.3776851296424866</leafValues></_>
        <_>
          <internalNodes>0 -1 51 0.005500485189259052</internalNodes>
          <leafValues>-0.21839873492717743 0.28920841217041016</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.3053939938545227</internalNodes>
          <leafValues>-0.103020578622818 0.6222121715545654</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.023899603635072708</internalNodes>
          <leafValues>0.4233468472957611 -0.18050915002822876</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.17168164253234863</internalNodes>
          <leafValues>-0.11362017691135406 0.4255756735801697</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.004379183053970337</internalNodes>
          <leafValues>-0.5175936818122864 0.07483479380607605</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.02416156977415085</internalNodes>
          <leafValues>0.316954106092453 -0.12327034026384354</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.008369382470846176</internalNodes>
          <leafValues>-0.15310560166835785 0.24245008826255798</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.028155770152807236</internalNodes>
          <leafValues>-0.0717819333076477 0.500252366065979</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0088493088260293</internalNodes>
          <leafValues>-0.5214316844940186 0.0708557739853859</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.12419220805168152</internalNodes>
          <leafValues>0.48286935687065125 -0.07363873720169067</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.11514318734407425</internalNodes>
          <leafValues>-0.15896987915039062 0.25173091888427734</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.009515808895230293</internalNodes>
          <leafValues>0.07971328496932983 -0.4354405999183655</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.00989026390016079</internalNodes>
          <leafValues>0.2514891028404236 -0.12310213595628738</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_><rects><_>0 0 15 13 -1.0</_><_>5 0 5 13 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 8 20 -1.0</_><_>4 3 4 20 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 3 12 13 -1.0</_><_>6 3 6 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 7 24 16 -1.0</_><_>8 7 8 16 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 8 12 14 -1.0</_><_>6 8 6 14 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 15 2 2 -1.0</_><_>1 15 1 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>0 16 24 3 -1.0</_><_>8 16 8 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 0 12 24 -1.0</_><_>5 0 4 24 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 1 14 20 -1.0</_><_>1 1 7 10 2.0</_><_>8 11 7 10 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 4 6 19 -1.0</_><_>4 4 3 19 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>1 15 12 6 -1.0</_><_>1 15 6 3 2.0</_><_>7 18 6 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 8 8 14 -1.0</_><_>2 8 4 7 2.0</_><_>6 15 4 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>2 18 12 2 -1.0</_><_>8 18 6 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 0 6 24 -1.0</_><_>3 0 3 12 2.0</_><_>6 12 3 12 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 9 15 15 -1.0</_><_>3 14 15 5 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>3 13 8 3 -1.0</_><_>3 14 8 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 6 15 16 -1.0</_><_>4 14 15 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 2 6 -1.0</_><_>4 10 2 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>4 8 15 6 -1.0</_><_>4 10 15 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 0 15 8 -1.0</_><_>5 4 15 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 18 2 -1.0</_><_>5 9 9 1 2.0</_><_>14 10 9 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 9 11 12 -1.0</_><_>5 15 11 6 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>5 19 13 4 -1.0</_><_>5 21 13 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 5 8 8 -1.0</_><_>6 9 8 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 10 8 4 -1.0</_><_>6 10 4 2 2.0</_><_>10 12 4 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>6 15 7 8 -1.0</_><_>6 19 7 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 0 10 6 -1.0</_><_>7 2 10 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 6 18 -1.0</_><_>7 11 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>7 2 11 18 -1.0</_><_>7 11 11 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>8 9 5 8 -1.0</_><_>8 13 5 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 0 3 6 -1.0</_><_>9 3 3 3 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 3 4 10 -1.0</_><_>9 8 4 5 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 9 2 9 -1.0</_><_>9 12 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>9 10 2 9 -1.0</_><_>9 13 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 3 4 18 -1.0</_><_>10 12 4 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 1 18 -1.0</_><_>10 13 1 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 4 5 16 -1.0</_><_>10 12 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 1 3 -1.0</_><_>10 7 1 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 6 12 18 -1.0</_><_>10 6 6 9 2.0</_><_>16 15 6 9 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 8 4 4 -1.0</_><_>10 8 2 2 2.0</_><_>12 10 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 9 2 9 -1.0</_><_>10 12 2 3 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 12 9 10 -1.0</_><_>13 12 3 10 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>10 16 12 7 -1.0</_><_>16 16 6 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 2 12 16 -1.0</_><_>11 2 6 8 2.0</_><_>17 10 6 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>11 10 4 4 -1.0</_><_>11 10 2 2 2.0</_><_>13 12 2 2 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 1 10 16 -1.0</_><_>12 1 5 8 2.0</_><_>17 9 5 8 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 3 12 18 -1.0</_><_>18 3 6 18 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 2 14 -1.0</_><_>12 14 2 7 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 7 12 7 -1.0</_><_>16 7 4 7 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>12 19 2 2 -1.0</_><_>12 19 1 1 2.0</_><_>13 20 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>13 16 2 1 -1.0</_><_>14 16 1 1 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 1 2 8 -1.0</_><_>14 5 2 4 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 5 10 13 -1.0</_><_>19 5 5 13 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>14 12 2 3 -1.0</_><_>14 13 2 1 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>15 11 9 12 -1.0</_><_>18 11 3 12 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>16 8 1 6 -1.0</_><_>16 10 1 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>17 5 6 17 -1.0</_><_>20 5 3 17 2.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>17 10 4 6 -1.0</_><_>17 12 4 2 3.0</_></rects><tilted>0</tilted></_>
    <_><rects><_>19 12 4 3 -1.0</_><_>19 13 4 1 3.0</_></rects><tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
