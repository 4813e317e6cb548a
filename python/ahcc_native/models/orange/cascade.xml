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
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4900041</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 585 -0.106714495</internalNodes>
          <leafValues>0.79201484 -0.72259945</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.1418415</internalNodes>
          <leafValues>-0.5534122 0.66502875</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.086981356</internalNodes>
          <leafValues>-0.34672907 0.43814567</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.006097241</internalNodes>
          <leafValues>-0.7597136 0.14671512</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.009715332</internalNodes>
          <leafValues>-0.8293789 0.10063776</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.00475365</internalNodes>
          <leafValues>-0.8755095 0.07748802</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.0005813495</internalNodes>
          <leafValues>0.18568632 -0.38288778</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.008014422</internalNodes>
          <leafValues>-0.9175056 0.07225458</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 -0.0013176482</internalNodes>
          <leafValues>0.18147032 -0.32849115</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.745328</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 527 -0.109923616</internalNodes>
          <leafValues>0.6502375 -0.6312584</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.15606049</internalNodes>
          <leafValues>-0.513518 0.6094204</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.07410934</internalNodes>
          <leafValues>-0.32764304 0.36753577</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.004995398</internalNodes>
          <leafValues>-0.7671503 0.114216074</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.0056929635</internalNodes>
          <leafValues>0.1272371 -0.7185196</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.003780629</internalNodes>
          <leafValues>0.25552848 -0.326639</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.009347105</internalNodes>
          <leafValues>0.080611184 -0.76631224</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.02526023</internalNodes>
          <leafValues>0.43674022 -0.18394107</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.08577645</internalNodes>
          <leafValues>0.41458467 -0.17170647</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.005724607</internalNodes>
          <leafValues>-0.22683808 0.2603182</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.008687938</internalNodes>
          <leafValues>0.07504274 -0.77999336</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.0133423805</internalNodes>
          <leafValues>-0.9593618 0.042912282</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.0064208144</internalNodes>
          <leafValues>0.04434353 -0.8016634</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.001385576</internalNodes>
          <leafValues>0.1791503 -0.2643927</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.025743065</internalNodes>
          <leafValues>0.32472417 -0.14881122</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.063830525</internalNodes>
          <leafValues>-0.10592636 0.6006857</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.6448971</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 622 -0.017360594</internalNodes>
          <leafValues>0.47428855 -0.6798965</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.23589662</internalNodes>
          <leafValues>-0.49622437 0.5303041</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.0041611353</internalNodes>
          <leafValues>0.38282448 -0.52762026</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.007796316</internalNodes>
          <leafValues>-0.84616035 0.1303034</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.060360454</internalNodes>
          <leafValues>-0.34783253 0.29339045</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0031249393</internalNodes>
          <leafValues>0.31140953 -0.28708085</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.010119509</internalNodes>
          <leafValues>-0.6159698 0.11167718</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.005044098</internalNodes>
          <leafValues>0.022750676 -0.7863548</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.025628146</internalNodes>
          <leafValues>0.3964257 -0.17492196</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.0051157665</internalNodes>
          <leafValues>0.13254832 -0.687258</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.16891903</internalNodes>
          <leafValues>0.5180222 -0.16398984</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.01887403</internalNodes>
          <leafValues>0.43064493 -0.11490512</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.024680544</internalNodes>
          <leafValues>-0.15302303 0.3594803</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.0006512109</internalNodes>
          <leafValues>0.2020749 -0.2660688</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.03177698</internalNodes>
          <leafValues>-0.15873097 0.34300518</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.006252518</internalNodes>
          <leafValues>-0.66764826 0.08620104</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.018418137</internalNodes>
          <leafValues>-0.13320272 0.50921804</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.0057615517</internalNodes>
          <leafValues>0.1300598 -0.46816424</leafValues></_>
        <_>
          <internalNodes>0 -1 654 0.012760228</internalNodes>
          <leafValues>-0.14144924 0.34877935</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.0045186225</internalNodes>
          <leafValues>-0.720228 0.0854671</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.008747648</internalNodes>
          <leafValues>0.124320745 -0.3514143</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.4268119</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 520 -0.17841664</internalNodes>
          <leafValues>0.5130123 -0.46662194</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.11251464</internalNodes>
          <leafValues>-0.44157144 0.4038511</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.0026687263</internalNodes>
          <leafValues>0.21440913 -0.43520743</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.010808209</internalNodes>
          <leafValues>-0.33154497 0.25873291</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.011251297</internalNodes>
          <leafValues>-0.40968853 0.17961985</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.0012856119</internalNodes>
          <leafValues>0.13091843 -0.42417532</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.002642495</internalNodes>
          <leafValues>0.11059501 -0.69361126</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.008864462</internalNodes>
          <leafValues>-0.8105262 0.04849196</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00038433226</internalNodes>
          <leafValues>-0.20871066 0.2641645</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0155107835</internalNodes>
          <leafValues>-0.2080295 0.2525077</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.0012190214</internalNodes>
          <leafValues>0.2179657 -0.2786699</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.17883275</internalNodes>
          <leafValues>-0.33500347 0.1872239</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.005187058</internalNodes>
          <leafValues>-0.73575634 0.094602674</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.009623689</internalNodes>
          <leafValues>0.038419347 -0.8942641</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.008827534</internalNodes>
          <leafValues>0.24384306 -0.19449605</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.23667687</internalNodes>
          <leafValues>0.6803055 -0.07948213</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.008216161</internalNodes>
          <leafValues>0.26215783 -0.16957818</leafValues></_>
        <_>
          <internalNodes>0 -1 961 0.059764586</internalNodes>
          <leafValues>-0.08680984 0.51312333</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.011866468</internalNodes>
          <leafValues>-0.61444956 0.06970605</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.0021308525</internalNodes>
          <leafValues>0.1586697 -0.23482014</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.035762466</internalNodes>
          <leafValues>-0.1575343 0.26408595</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 0.007862879</internalNodes>
          <leafValues>0.051405057 -0.84676087</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.005570826</internalNodes>
          <leafValues>0.08000936 -0.48040274</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.011254091</internalNodes>
          <leafValues>-0.48443156 0.080346964</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.012757165</internalNodes>
          <leafValues>0.2426792 -0.1583147</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0054361233</internalNodes>
          <leafValues>-0.6510551 0.04945461</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.06214589</internalNodes>
          <leafValues>-0.06748612 0.54601604</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.0002164791</internalNodes>
          <leafValues>-0.15041615 0.22483361</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.3924557</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 384 0.06764226</internalNodes>
          <leafValues>-0.6047904 0.39417288</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.0036933995</internalNodes>
          <leafValues>0.3266674 -0.45717213</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.02727783</internalNodes>
          <leafValues>-0.44350538 0.2946355</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 -0.0010625302</internalNodes>
          <leafValues>0.22115275 -0.34439543</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.015552137</internalNodes>
          <leafValues>0.33003518 -0.19996399</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.0019278068</internalNodes>
          <leafValues>-0.18562348 0.29687366</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.008417062</internalNodes>
          <leafValues>-0.75817084 0.056964763</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 -0.013589387</internalNodes>
          <leafValues>0.15765733 -0.30695558</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.009084953</internalNodes>
          <leafValues>0.06465267 -0.7094627</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.0044712643</internalNodes>
          <leafValues>0.062467355 -0.59574157</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.049370997</internalNodes>
          <leafValues>0.5031173 -0.09127597</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.032146595</internalNodes>
          <leafValues>-0.14421502 0.34731892</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.006466601</internalNodes>
          <leafValues>-0.5513146 0.06351701</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.002420804</internalNodes>
          <leafValues>0.17388554 -0.25858825</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.046218835</internalNodes>
          <leafValues>-0.119839296 0.30089256</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.018061498</internalNodes>
          <leafValues>0.3383692 -0.1405099</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.0050217267</internalNodes>
          <leafValues>0.04481101 -0.87302047</leafValues></_>
        <_>
          <internalNodes>0 -1 852 0.0051198406</internalNodes>
          <leafValues>0.05504714 -0.48796132</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.0132975485</internalNodes>
          <leafValues>-0.08510183 0.44350967</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.0023607234</internalNodes>
          <leafValues>0.17902616 -0.20126028</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.0004598106</internalNodes>
          <leafValues>-0.16224684 0.23899744</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.005096064</internalNodes>
          <leafValues>0.044767484 -0.89555144</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.0024624749</internalNodes>
          <leafValues>-0.13480082 0.2693047</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.005422746</internalNodes>
          <leafValues>0.05445748 -0.7402267</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 -0.014348233</internalNodes>
          <leafValues>0.30026427 -0.12596868</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.15777671</internalNodes>
          <leafValues>0.54790515 -0.07850832</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0078111785</internalNodes>
          <leafValues>-0.18641381 0.22424214</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.009856873</internalNodes>
          <leafValues>0.053283926 -0.58652997</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.38068515</internalNodes>
          <leafValues>0.76079017 -0.040931977</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.00035390005</internalNodes>
          <leafValues>0.08762853 -0.4136293</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.010103162</internalNodes>
          <leafValues>-0.08580953 0.37650612</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 -0.015849497</internalNodes>
          <leafValues>0.3212976 -0.092705175</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0004291471</internalNodes>
          <leafValues>0.10420735 -0.3085282</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.23506218</internalNodes>
          <leafValues>-0.058582246 0.5938145</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.0004229343</internalNodes>
          <leafValues>0.16699797 -0.18679394</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.3493348</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 628 -0.01783118</internalNodes>
          <leafValues>0.40335196 -0.40816328</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.06293029</internalNodes>
          <leafValues>-0.4948532 0.2880698</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.013177744</internalNodes>
          <leafValues>-0.33277008 0.26324043</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.0020867046</internalNodes>
          <leafValues>0.23867977 -0.40706044</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.0075235814</internalNodes>
          <leafValues>0.10608955 -0.4778701</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.01277262</internalNodes>
          <leafValues>-0.16476691 0.34895095</leafValues></_>
        <_>
          <internalNodes>0 -1 989 0.0010516611</internalNodes>
          <leafValues>-0.20917563 0.25929072</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.0048590554</internalNodes>
          <leafValues>0.0759055 -0.6472668</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.0048117572</internalNodes>
          <leafValues>-0.47150993 0.073213995</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.0052987663</internalNodes>
          <leafValues>0.062005043 -0.6062558</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 -0.030400688</internalNodes>
          <leafValues>0.23199487 -0.17060603</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.00047610805</internalNodes>
          <leafValues>0.10585953 -0.34128508</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.002054682</internalNodes>
          <leafValues>0.35697192 -0.10762336</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.019913396</internalNodes>
          <leafValues>-0.3446392 0.1034297</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.0061199404</internalNodes>
          <leafValues>0.08388478 -0.39546865</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.011967797</internalNodes>
          <leafValues>0.40023112 -0.09002273</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.0016221774</internalNodes>
          <leafValues>0.13424312 -0.27799335</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.021962598</internalNodes>
          <leafValues>0.34734216 -0.10442111</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0027819457</internalNodes>
          <leafValues>-0.11889396 0.27510026</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 -0.005413035</internalNodes>
          <leafValues>-0.4495419 0.07762646</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.005794414</internalNodes>
          <leafValues>-0.9014931 0.031416975</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.0033815927</internalNodes>
          <leafValues>-0.77304375 0.026577637</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.0048920186</internalNodes>
          <leafValues>0.024132814 -0.8530876</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0043804944</internalNodes>
          <leafValues>0.17698856 -0.14927371</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.008269974</internalNodes>
          <leafValues>-0.07890776 0.36615628</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.010706004</internalNodes>
          <leafValues>0.04118044 -0.67945915</leafValues></_>
        <_>
          <internalNodes>0 -1 834 0.03544708</internalNodes>
          <leafValues>-0.107969604 0.24913326</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.042488366</internalNodes>
          <leafValues>0.38404208 -0.08348177</leafValues></_>
        <_>
          <internalNodes>0 -1 984 0.010817586</internalNodes>
          <leafValues>0.059513204 -0.53817815</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.011588191</internalNodes>
          <leafValues>0.25547567 -0.1068093</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00066678465</internalNodes>
          <leafValues>0.16605723 -0.1719936</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.016519373</internalNodes>
          <leafValues>-0.7068943 0.038216747</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.061596453</internalNodes>
          <leafValues>-0.03786397 0.8618895</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.008271885</internalNodes>
          <leafValues>-0.7319629 0.044429183</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0046065017</internalNodes>
          <leafValues>0.14449404 -0.16600543</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.12220873</internalNodes>
          <leafValues>0.47621718 -0.060374323</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.0011275166</internalNodes>
          <leafValues>-0.26795098 0.11240863</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.05018469</internalNodes>
          <leafValues>0.717061 -0.039568946</leafValues></_>
        <_>
          <internalNodes>0 -1 197 3.8451075e-05</internalNodes>
          <leafValues>-0.15186392 0.16840029</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.00042995578</internalNodes>
          <leafValues>0.16355678 -0.1458882</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.0058453465</internalNodes>
          <leafValues>-0.5750063 0.055074777</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.0052782847</internalNodes>
          <leafValues>-0.12782663 0.18969047</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.005749913</internalNodes>
          <leafValues>0.034181412 -0.71277153</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 0.0004622858</internalNodes>
          <leafValues>-0.080975175 0.32057145</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.0029994221</internalNodes>
          <leafValues>0.123913154 -0.20804308</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00807604</internalNodes>
          <leafValues>-0.9368214 0.023817563</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.3491824</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 970 -0.004108981</internalNodes>
          <leafValues>0.3990348 -0.5224131</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.016903237</internalNodes>
          <leafValues>-0.5607304 0.23056456</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.003203291</internalNodes>
          <leafValues>0.24560241 -0.3070641</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.014360048</internalNodes>
          <leafValues>0.13600819 -0.6128734</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.011663129</internalNodes>
          <leafValues>-0.66638005 0.0972055</leafValues></_>
        <_>
          <internalNodes>0 -1 958 0.0046643144</internalNodes>
          <leafValues>0.11005611 -0.48076537</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.00014877514</internalNodes>
          <leafValues>-0.26862612 0.21625902</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.009653275</internalNodes>
          <leafValues>-0.28677964 0.22544791</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.007636912</internalNodes>
          <leafValues>-0.43123305 0.07811608</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0036212727</internalNodes>
          <leafValues>-0.31002337 0.119931675</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.15761748</internalNodes>
          <leafValues>0.48400226 -0.07676335</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.000906728</internalNodes>
          <leafValues>-0.14320333 0.3139568</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.031669345</internalNodes>
          <leafValues>-0.50582147 0.076762445</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.0009269299</internalNodes>
          <leafValues>0.10926803 -0.32737994</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0037372583</internalNodes>
          <leafValues>-0.5471757 0.07105111</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00084303506</internalNodes>
          <leafValues>0.31255177 -0.12627016</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.007767729</internalNodes>
          <leafValues>-0.46385288 0.08999889</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.0022171582</internalNodes>
          <leafValues>-0.18703158 0.18113063</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.0049596517</internalNodes>
          <leafValues>0.056438457 -0.5875485</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.04538183</internalNodes>
          <leafValues>-0.07381057 0.4330045</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.010855675</internalNodes>
          <leafValues>-0.59071094 0.053151306</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.011907569</internalNodes>
          <leafValues>0.052764636 -0.50827014</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.008943233</internalNodes>
          <leafValues>-0.46562147 0.05660983</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.0022248635</internalNodes>
          <leafValues>0.14989097 -0.20799556</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.0027142141</internalNodes>
          <leafValues>-0.19846359 0.15801558</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.0005281358</internalNodes>
          <leafValues>-0.18128498 0.1683643</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.03396339</internalNodes>
          <leafValues>0.31017473 -0.11017596</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.0063489415</internalNodes>
          <leafValues>0.059105337 -0.56067896</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.0035942872</internalNodes>
          <leafValues>-0.16597514 0.17016545</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.005281412</internalNodes>
          <leafValues>0.15677384 -0.19678493</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.014499944</internalNodes>
          <leafValues>-0.10093471 0.3391366</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.030656591</internalNodes>
          <leafValues>0.49418655 -0.050670456</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0009200083</internalNodes>
          <leafValues>0.14388643 -0.19199549</leafValues></_>
        <_>
          <internalNodes>0 -1 858 0.0045556724</internalNodes>
          <leafValues>0.057539903 -0.47473645</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.012706481</internalNodes>
          <leafValues>-0.062461033 0.5244746</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.11264703</internalNodes>
          <leafValues>-0.031929296 0.64589953</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.027590418</internalNodes>
          <leafValues>0.30250174 -0.09590467</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.5199061</internalNodes>
          <leafValues>0.6267435 -0.04149183</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.00019909895</internalNodes>
          <leafValues>-0.1134889 0.23622708</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.11678922</internalNodes>
          <leafValues>-0.2189589 0.12604907</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.002347865</internalNodes>
          <leafValues>0.16702172 -0.17549656</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.015175426</internalNodes>
          <leafValues>0.07280037 -0.40635577</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.3078941</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 46 -0.038597867</internalNodes>
          <leafValues>0.3794337 -0.31963626</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.004953212</internalNodes>
          <leafValues>0.3047073 -0.34784395</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0032547466</internalNodes>
          <leafValues>-0.33674178 0.19587246</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.0028590623</internalNodes>
          <leafValues>0.45571303 -0.09960712</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 0.001293449</internalNodes>
          <leafValues>-0.1830648 0.33892325</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.01832144</internalNodes>
          <leafValues>-0.2367624 0.23021182</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.007961889</internalNodes>
          <leafValues>0.05231615 -0.59713954</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.0025074522</internalNodes>
          <leafValues>0.1805724 -0.2083871</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.0054678195</internalNodes>
          <leafValues>0.20043752 -0.18063344</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.008794581</internalNodes>
          <leafValues>-0.38985592 0.1058677</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.005597604</internalNodes>
          <leafValues>-0.074775554 0.49764046</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.00046226993</internalNodes>
          <leafValues>-0.17082231 0.20526524</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.007926643</internalNodes>
          <leafValues>0.2600479 -0.12747554</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.0006279084</internalNodes>
          <leafValues>0.10554046 -0.33977962</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.022049291</internalNodes>
          <leafValues>0.24324377 -0.13436784</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.0045547998</internalNodes>
          <leafValues>-0.108471416 0.33596912</leafValues></_>
        <_>
          <internalNodes>0 -1 121 3.8542865e-05</internalNodes>
          <leafValues>-0.17366208 0.19261469</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.00449021</internalNodes>
          <leafValues>0.062193383 -0.4781534</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.011108002</internalNodes>
          <leafValues>-0.3973308 0.06719889</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 0.0075355014</internalNodes>
          <leafValues>-0.24158795 0.1269355</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.002234113</internalNodes>
          <leafValues>-0.20903328 0.14771944</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.019720271</internalNodes>
          <leafValues>-0.090218775 0.28773344</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -3.859413e-05</internalNodes>
          <leafValues>0.25401083 -0.12790127</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.0005298258</internalNodes>
          <leafValues>-0.07435115 0.35740873</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.004952999</internalNodes>
          <leafValues>0.041747056 -0.6937878</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0016793436</internalNodes>
          <leafValues>-0.22497861 0.10330801</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.0030135722</internalNodes>
          <leafValues>-0.21254617 0.11245999</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.008306401</internalNodes>
          <leafValues>0.11860639 -0.27043745</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 -0.001136512</internalNodes>
          <leafValues>-0.124014914 0.23526849</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.0042760945</internalNodes>
          <leafValues>-0.15001783 0.25357765</leafValues></_>
        <_>
          <internalNodes>0 -1 675 0.024426777</internalNodes>
          <leafValues>0.05590079 -0.4926181</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.00022292559</internalNodes>
          <leafValues>0.20405217 -0.117154345</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.012719025</internalNodes>
          <leafValues>-0.6596829 0.038774952</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 -0.00015154117</internalNodes>
          <leafValues>-0.16660509 0.13361038</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.029663444</internalNodes>
          <leafValues>-0.14306581 0.18412873</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.02054869</internalNodes>
          <leafValues>-0.6933428 0.031401627</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.0144682955</internalNodes>
          <leafValues>0.22875923 -0.108462304</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.0030436523</internalNodes>
          <leafValues>-0.29770035 0.098155886</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.02315611</internalNodes>
          <leafValues>0.3520745 -0.06796545</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.00036098255</internalNodes>
          <leafValues>0.33398265 -0.066062614</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0045097503</internalNodes>
          <leafValues>-0.82599485 0.02902509</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.0002912117</internalNodes>
          <leafValues>-0.08575582 0.26055524</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.031273156</internalNodes>
          <leafValues>0.4172102 -0.0498662</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.0011767696</internalNodes>
          <leafValues>-0.15289621 0.15999423</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.08385955</internalNodes>
          <leafValues>0.42356494 -0.05850389</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0038663063</internalNodes>
          <leafValues>0.03403015 -0.80506426</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.06988792</internalNodes>
          <leafValues>0.021105867 -0.707837</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.40341374</internalNodes>
          <leafValues>0.7006897 -0.033327512</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.00395104</internalNodes>
          <leafValues>-0.35486746 0.06954884</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.00016910171</internalNodes>
          <leafValues>-0.15458217 0.1383672</leafValues></_>
        <_>
          <internalNodes>0 -1 939 0.031460293</internalNodes>
          <leafValues>-0.120675914 0.16672593</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.09434992</internalNodes>
          <leafValues>0.48058087 -0.05161048</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.020958792</internalNodes>
          <leafValues>0.54447 -0.043676727</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.2670147</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 220 0.0313136</internalNodes>
          <leafValues>-0.36523125 0.3249476</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.013438974</internalNodes>
          <leafValues>0.38510376 -0.22946987</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.0046353433</internalNodes>
          <leafValues>-0.43320262 0.17640728</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.0007528147</internalNodes>
          <leafValues>0.17815475 -0.44536164</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0025577517</internalNodes>
          <leafValues>0.14219 -0.3126177</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.007411061</internalNodes>
          <leafValues>0.31836203 -0.14246316</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.0041000573</internalNodes>
          <leafValues>-0.33135405 0.12720248</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 6.3261745e-05</internalNodes>
          <leafValues>-0.1657399 0.23927481</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -3.6377434e-05</internalNodes>
          <leafValues>0.19698918 -0.18054886</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.003548808</internalNodes>
          <leafValues>-0.15031143 0.22195286</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.0036195288</internalNodes>
          <leafValues>0.13560307 -0.25616288</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.0052995104</internalNodes>
          <leafValues>0.064733714 -0.49689698</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.04626426</internalNodes>
          <leafValues>0.046853237 -0.6235023</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.007872058</internalNodes>
          <leafValues>0.31026608 -0.10209098</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.0010779186</internalNodes>
          <leafValues>-0.11479444 0.26210192</leafValues></_>
        <_>
          <internalNodes>0 -1 375 4.8985275e-05</internalNodes>
          <leafValues>-0.14670357 0.17188711</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.006410411</internalNodes>
          <leafValues>-0.56499267 0.045698334</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.0015055756</internalNodes>
          <leafValues>0.071452595 -0.3374576</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.0010169238</internalNodes>
          <leafValues>-0.16297361 0.20825891</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.08017136</internalNodes>
          <leafValues>0.32545164 -0.08925707</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.0023027596</internalNodes>
          <leafValues>-0.13013715 0.22361715</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.0002590095</internalNodes>
          <leafValues>0.28426805 -0.081523195</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.02086762</internalNodes>
          <leafValues>0.046326496 -0.5583515</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.90423787</internalNodes>
          <leafValues>-0.59597105 0.039369352</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.006628967</internalNodes>
          <leafValues>0.035539072 -0.64501446</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0004736067</internalNodes>
          <leafValues>0.26927355 -0.09193964</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.0076982924</internalNodes>
          <leafValues>-0.7218509 0.03415272</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 3.653753e-05</internalNodes>
          <leafValues>-0.15383525 0.16418217</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.0009138533</internalNodes>
          <leafValues>-0.091674775 0.2548006</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.014342543</internalNodes>
          <leafValues>-0.31925967 0.07694802</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0017486082</internalNodes>
          <leafValues>0.05791525 -0.3907977</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.0014044099</internalNodes>
          <leafValues>0.25304142 -0.105132475</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.030868728</internalNodes>
          <leafValues>0.08076306 -0.3159286</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.003276021</internalNodes>
          <leafValues>0.052702624 -0.4025147</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.0055196304</internalNodes>
          <leafValues>-0.32389453 0.06842313</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.00014090381</internalNodes>
          <leafValues>-0.096276 0.22427829</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.012467625</internalNodes>
          <leafValues>0.033425603 -0.8538131</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.0028078055</internalNodes>
          <leafValues>-0.09631927 0.23944442</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.0014548651</internalNodes>
          <leafValues>0.11158137 -0.26341254</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.038695734</internalNodes>
          <leafValues>-0.042297553 0.6280271</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.023390336</internalNodes>
          <leafValues>0.49572638 -0.033391625</leafValues></_>
        <_>
          <internalNodes>0 -1 707 0.0006776678</internalNodes>
          <leafValues>-0.27448812 0.104987435</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 0.00050290197</internalNodes>
          <leafValues>-0.06878091 0.3216062</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.0068762917</internalNodes>
          <leafValues>0.0572017 -0.4631439</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.00021248174</internalNodes>
          <leafValues>0.13261512 -0.1790925</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 7.1415925e-05</internalNodes>
          <leafValues>-0.1810624 0.12634872</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.00042379252</internalNodes>
          <leafValues>-0.07712651 0.30721608</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.005521929</internalNodes>
          <leafValues>-0.5153517 0.0486394</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -3.8287188e-05</internalNodes>
          <leafValues>0.16756329 -0.11875098</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.006472296</internalNodes>
          <leafValues>0.03143794 -0.6810793</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.012705525</internalNodes>
          <leafValues>-0.71034914 0.021581657</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0006326692</internalNodes>
          <leafValues>0.39461818 -0.059884366</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00355093</internalNodes>
          <leafValues>0.031196296 -0.7560034</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.40942517</internalNodes>
          <leafValues>0.81959474 -0.028541809</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.3243536</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 0.25176036</internalNodes>
          <leafValues>-0.36752138 0.38566554</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.014269519</internalNodes>
          <leafValues>0.2975088 -0.4537968</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.0023340066</internalNodes>
          <leafValues>0.25731343 -0.33900043</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.010181075</internalNodes>
          <leafValues>0.33891 -0.14321674</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.003256932</internalNodes>
          <leafValues>0.077274196 -0.5703325</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.39550376</internalNodes>
          <leafValues>0.7154217 -0.13130625</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.048305765</internalNodes>
          <leafValues>-0.04992379 0.42023507</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.015686221</internalNodes>
          <leafValues>0.2560015 -0.16827002</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0020176396</internalNodes>
          <leafValues>-0.36867234 0.06579002</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.0022035684</internalNodes>
          <leafValues>0.10748117 -0.31810516</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0048092837</internalNodes>
          <leafValues>-0.58831394 0.052002344</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.007896526</internalNodes>
          <leafValues>-0.5991568 0.048962455</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.04710505</internalNodes>
          <leafValues>-0.0740199 0.4370358</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.018462192</internalNodes>
          <leafValues>-0.09298078 0.31631455</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.0031138277</internalNodes>
          <leafValues>0.0734764 -0.46715137</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.004472574</internalNodes>
          <leafValues>0.0493919 -0.48766005</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.0030423282</internalNodes>
          <leafValues>-0.7344683 0.028844759</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.0046004066</internalNodes>
          <leafValues>-0.44959775 0.045739047</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0038633705</internalNodes>
          <leafValues>0.10622426 -0.20910697</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.021086559</internalNodes>
          <leafValues>-0.054258555 0.45149088</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.003437925</internalNodes>
          <leafValues>0.123381555 -0.19850932</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.2011936</internalNodes>
          <leafValues>-0.052669518 0.53305423</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.02434268</internalNodes>
          <leafValues>0.49031368 -0.042022586</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0055724964</internalNodes>
          <leafValues>-0.35120782 0.0636341</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.020293877</internalNodes>
          <leafValues>0.2190886 -0.103385374</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.029057037</internalNodes>
          <leafValues>-0.07230575 0.32033285</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.29623634</internalNodes>
          <leafValues>0.48113662 -0.034405388</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.0072700744</internalNodes>
          <leafValues>-0.12288543 0.20297971</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.0020826068</internalNodes>
          <leafValues>0.11427471 -0.2223171</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.00062998093</internalNodes>
          <leafValues>0.07468561 -0.3090466</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.002767656</internalNodes>
          <leafValues>0.04032515 -0.49793932</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.066228375</internalNodes>
          <leafValues>0.44714904 -0.050573222</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.0029870262</internalNodes>
          <leafValues>0.059055023 -0.3694702</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.005971656</internalNodes>
          <leafValues>0.02333774 -0.8188099</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.0003503645</internalNodes>
          <leafValues>0.27542466 -0.07970604</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.009562978</internalNodes>
          <leafValues>-0.21912561 0.09419055</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0262691</internalNodes>
          <leafValues>0.36635193 -0.055698097</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.04231029</internalNodes>
          <leafValues>-0.16380534 0.14029416</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.0078915935</internalNodes>
          <leafValues>0.025421122 -0.7944632</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.0006879519</internalNodes>
          <leafValues>0.11804794 -0.16115946</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.005072711</internalNodes>
          <leafValues>-0.427116 0.047275465</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.0019391286</internalNodes>
          <leafValues>-0.25698858 0.07223412</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.00070414867</internalNodes>
          <leafValues>0.39593098 -0.047727384</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.0002650717</internalNodes>
          <leafValues>-0.14727823 0.12220126</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.002130286</internalNodes>
          <leafValues>-0.09970356 0.22054034</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.0065791495</internalNodes>
          <leafValues>-0.6977901 0.029211065</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.0076253866</internalNodes>
          <leafValues>0.19851677 -0.09801606</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.008160779</internalNodes>
          <leafValues>-0.6743718 0.03235754</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -4.7033725e-05</internalNodes>
          <leafValues>0.12101822 -0.15372545</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.0010403065</internalNodes>
          <leafValues>-0.10990649 0.18442693</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0048945937</internalNodes>
          <leafValues>-0.3889447 0.05403404</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.004214898</internalNodes>
          <leafValues>0.042680386 -0.40590075</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -9.962915e-05</internalNodes>
          <leafValues>-0.14470106 0.12851527</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.28958106</internalNodes>
          <leafValues>-0.56335425 0.031052593</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-1.2315588</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 755 -0.0048009614</internalNodes>
          <leafValues>0.32818034 -0.27616563</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.00082103733</internalNodes>
          <leafValues>0.19787207 -0.38839775</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0022602086</internalNodes>
          <leafValues>-0.21145098 0.32238632</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.16496205</internalNodes>
          <leafValues>-0.29161212 0.21813865</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.02772238</internalNodes>
          <leafValues>0.22873926 -0.18476138</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.007383517</internalNodes>
          <leafValues>-0.40043738 0.05894254</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.02283527</internalNodes>
          <leafValues>-0.081776135 0.44301134</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0029955306</internalNodes>
          <leafValues>-0.10509607 0.30679876</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.012359462</internalNodes>
          <leafValues>0.3086196 -0.10072543</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.0031277926</internalNodes>
          <leafValues>-0.24872896 0.15573809</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.014917385</internalNodes>
          <leafValues>0.07469626 -0.37884206</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.0028786142</internalNodes>
          <leafValues>0.11170251 -0.2617336</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.020964423</internalNodes>
          <leafValues>-0.09086388 0.35273328</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.009937378</internalNodes>
          <leafValues>-0.36595732 0.07798895</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.012749111</internalNodes>
          <leafValues>0.0775332 -0.33887643</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.024021776</internalNodes>
          <leafValues>0.37184587 -0.06907013</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.0055091614</internalNodes>
          <leafValues>-0.4713878 0.059235338</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.010936584</internalNodes>
          <leafValues>-0.42448238 0.05430417</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.00033564318</internalNodes>
          <leafValues>0.2129465 -0.09975674</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.004022029</internalNodes>
          <leafValues>-0.119071804 0.1657261</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.00056219025</internalNodes>
          <leafValues>-0.10911055 0.21471883</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.005660508</internalNodes>
          <leafValues>0.038445994 -0.7444572</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.00056630466</internalNodes>
          <leafValues>0.1785492 -0.121245176</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.0008711921</internalNodes>
          <leafValues>0.13646044 -0.16813083</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.023336345</internalNodes>
          <leafValues>-0.060089074 0.44903076</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 0.006557949</internalNodes>
          <leafValues>-0.07041628 0.27429894</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.012285625</internalNodes>
          <leafValues>0.07971568 -0.28793126</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.017589536</internalNodes>
          <leafValues>0.08212193 -0.2674489</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.0027729082</internalNodes>
          <leafValues>-0.24788281 0.09684351</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.004252722</internalNodes>
          <leafValues>-0.056681506 0.35603297</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.0005866969</internalNodes>
          <leafValues>0.2918029 -0.06424084</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.008459549</internalNodes>
          <leafValues>0.04641297 -0.43061993</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0085867755</internalNodes>
          <leafValues>-0.5672245 0.030466205</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.00035364492</internalNodes>
          <leafValues>0.24067914 -0.079159535</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.010277852</internalNodes>
          <leafValues>0.027110863 -0.72053194</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.008666383</internalNodes>
          <leafValues>0.37675178 -0.05048984</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.05246423</internalNodes>
          <leafValues>-0.03617792 0.44814625</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.0024754917</internalNodes>
          <leafValues>-0.16293313 0.12101719</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00090557116</internalNodes>
          <leafValues>-0.19989227 0.09987642</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.010748377</internalNodes>
          <leafValues>0.04892204 -0.36281347</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.0005376379</internalNodes>
          <leafValues>-0.058986638 0.3206186</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0026572775</internalNodes>
          <leafValues>-0.24138227 0.07855294</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.024659518</internalNodes>
          <leafValues>0.02395837 -0.68421006</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.0003378936</internalNodes>
          <leafValues>0.14565492 -0.1261618</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.0068621794</internalNodes>
          <leafValues>0.030178478 -0.64071697</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 -0.00061438285</internalNodes>
          <leafValues>0.37529787 -0.05587398</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.057769883</internalNodes>
          <leafValues>0.24316607 -0.082377635</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.00039005757</internalNodes>
          <leafValues>-0.14382187 0.15256052</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.009371612</internalNodes>
          <leafValues>0.018921638 -0.847176</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.030266687</internalNodes>
          <leafValues>-0.4303149 0.038787887</leafValues></_>
        <_>
          <internalNodes>0 -1 581 0.0155754145</internalNodes>
          <leafValues>0.044251695 -0.45519385</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.002910797</internalNodes>
          <leafValues>0.087219894 -0.19493468</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.0005748585</internalNodes>
          <leafValues>-0.14932716 0.12177692</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 0.00011196406</internalNodes>
          <leafValues>-0.090380706 0.20975271</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 -0.0034196407</internalNodes>
          <leafValues>-0.2516638 0.07367171</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.00028779038</internalNodes>
          <leafValues>-0.10900216 0.1662934</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.0072777965</internalNodes>
          <leafValues>-0.68709433 0.025208604</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0006124542</internalNodes>
          <leafValues>0.30500865 -0.065468624</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0035386318</internalNodes>
          <leafValues>-0.38905364 0.048031315</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.0053332364</internalNodes>
          <leafValues>-0.56308 0.028331822</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0010672286</internalNodes>
          <leafValues>0.096104346 -0.17480445</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.0005386805</internalNodes>
          <leafValues>-0.13685478 0.12242452</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.0072579007</internalNodes>
          <leafValues>-0.07707725 0.23490092</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.01298816</internalNodes>
          <leafValues>0.2731014 -0.08127949</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.0010510475</internalNodes>
          <leafValues>0.13163708 -0.14553526</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0044004577</internalNodes>
          <leafValues>-0.48834652 0.036534064</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.00038035007</internalNodes>
          <leafValues>0.2629289 -0.069972515</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.004156759</internalNodes>
          <leafValues>-0.27442315 0.064343624</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.0010115947</internalNodes>
          <leafValues>-0.15747492 0.108776055</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.0009815329</internalNodes>
          <leafValues>0.08612276 -0.21029876</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.00959569</internalNodes>
          <leafValues>-0.089156 0.21094714</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-1.1807188</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 399 -0.28686738</internalNodes>
          <leafValues>0.4605364 -0.28916338</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.016438387</internalNodes>
          <leafValues>-0.22786205 0.30265644</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.013692822</internalNodes>
          <leafValues>0.19558045 -0.33529645</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.0010191686</internalNodes>
          <leafValues>0.1362001 -0.28815603</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.0002695977</internalNodes>
          <leafValues>-0.3059655 0.12120666</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.0018591527</internalNodes>
          <leafValues>0.08731299 -0.30446228</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.0027946366</internalNodes>
          <leafValues>0.07876519 -0.43703207</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.033865336</internalNodes>
          <leafValues>-0.14336516 0.3232587</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.0035437252</internalNodes>
          <leafValues>0.12567726 -0.36863127</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 -0.0060405126</internalNodes>
          <leafValues>-0.29318663 0.042315643</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.000117916934</internalNodes>
          <leafValues>0.106268704 -0.265603</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.0061560646</internalNodes>
          <leafValues>-0.546489 0.045333322</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.013496323</internalNodes>
          <leafValues>-0.47119227 0.04733584</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.5071546</internalNodes>
          <leafValues>0.74245715 -0.032834996</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.0018748479</internalNodes>
          <leafValues>-0.19875008 0.12841302</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.0078507215</internalNodes>
          <leafValues>-0.1321845 0.18055084</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.0099643245</internalNodes>
          <leafValues>0.16988133 -0.13336907</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.019295905</internalNodes>
          <leafValues>0.33102855 -0.071855634</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.050362192</internalNodes>
          <leafValues>-0.112436034 0.18991023</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.0023420164</internalNodes>
          <leafValues>0.036919065 -0.52972174</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.028518444</internalNodes>
          <leafValues>0.5158458 -0.040308416</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.009654323</internalNodes>
          <leafValues>-0.65361446 0.034672353</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.0031011112</internalNodes>
          <leafValues>-0.37544435 0.046479907</leafValues></_>
        <_>
          <internalNodes>0 -1 761 0.006402652</internalNodes>
          <leafValues>-0.09179473 0.20183279</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.0025872104</internalNodes>
          <leafValues>-0.3641189 0.050627813</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.004803032</internalNodes>
          <leafValues>0.06121889 -0.2900085</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0004160791</internalNodes>
          <leafValues>0.3002687 -0.064674936</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0035349033</internalNodes>
          <leafValues>-0.44046488 0.049920786</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.010775181</internalNodes>
          <leafValues>-0.09734453 0.20999713</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0031075256</internalNodes>
          <leafValues>-0.1693775 0.12456441</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.0070364624</internalNodes>
          <leafValues>-0.5505351 0.026472257</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.0063208407</internalNodes>
          <leafValues>-0.39779854 0.043336987</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.004244198</internalNodes>
          <leafValues>0.046489768 -0.36896113</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.008515786</internalNodes>
          <leafValues>-0.5795128 0.030833377</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.0003734469</internalNodes>
          <leafValues>-0.073031954 0.29565898</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.0025645846</internalNodes>
          <leafValues>0.045298252 -0.41256472</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.00064159406</internalNodes>
          <leafValues>0.3814316 -0.044455927</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.0042617</internalNodes>
          <leafValues>0.052892905 -0.33518147</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.012636731</internalNodes>
          <leafValues>0.20887227 -0.08644746</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.0029506413</internalNodes>
          <leafValues>0.037264016 -0.48875156</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.00849921</internalNodes>
          <leafValues>-0.706248 0.020192197</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.00273696</internalNodes>
          <leafValues>-0.6707272 0.02162726</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.00040350965</internalNodes>
          <leafValues>-0.07093293 0.24917802</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.009140408</internalNodes>
          <leafValues>0.04302567 -0.41519913</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.051233504</internalNodes>
          <leafValues>0.5995004 -0.02764472</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.009664811</internalNodes>
          <leafValues>0.18068618 -0.09650786</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.004201974</internalNodes>
          <leafValues>-0.5144166 0.03580588</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.0004343189</internalNodes>
          <leafValues>0.2901338 -0.05616718</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 0.005910234</internalNodes>
          <leafValues>0.024015335 -0.73258215</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.012811262</internalNodes>
          <leafValues>-0.059612215 0.28920826</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0075808726</internalNodes>
          <leafValues>0.35414886 -0.043629132</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.0003201738</internalNodes>
          <leafValues>-0.12184577 0.16166748</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0046167066</internalNodes>
          <leafValues>-0.6137102 0.025994161</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0034013381</internalNodes>
          <leafValues>0.027143281 -0.50307167</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.17158043</internalNodes>
          <leafValues>-0.5938074 0.02501696</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.004872532</internalNodes>
          <leafValues>0.01670416 -0.76209414</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 0.00045394019</internalNodes>
          <leafValues>-0.06265216 0.26643375</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.0033200528</internalNodes>
          <leafValues>0.032315407 -0.49863014</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.009488102</internalNodes>
          <leafValues>0.26374853 -0.06197654</leafValues></_>
        <_>
          <internalNodes>0 -1 619 0.0034046988</internalNodes>
          <leafValues>0.044968113 -0.3887883</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.0006159049</internalNodes>
          <leafValues>0.23528178 -0.071915045</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0014785542</internalNodes>
          <leafValues>0.076447636 -0.2370894</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.0045432076</internalNodes>
          <leafValues>-0.25159875 0.072808094</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 0.00032298407</internalNodes>
          <leafValues>0.13432892 -0.16464669</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.0020165392</internalNodes>
          <leafValues>-0.12371149 0.13718174</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.023616591</internalNodes>
          <leafValues>-0.08675476 0.20676985</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.013344897</internalNodes>
          <leafValues>-0.18242589 0.120873205</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>90</maxWeakCount>
      <stageThreshold>-1.1528249</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 448 0.10776454</internalNodes>
          <leafValues>-0.34623015 0.2093359</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.011172448</internalNodes>
          <leafValues>0.21810421 -0.3128855</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0029042168</internalNodes>
          <leafValues>0.11232724 -0.37224957</leafValues></_>
        <_>
          <internalNodes>0 -1 671 0.009382451</internalNodes>
          <leafValues>0.10586678 -0.36005628</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.0022692834</internalNodes>
          <leafValues>0.13499677 -0.30228397</leafValues></_>
        <_>
          <internalNodes>0 -1 988 4.817635e-05</internalNodes>
          <leafValues>-0.17142758 0.15870482</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0037386736</internalNodes>
          <leafValues>-0.14686285 0.19328833</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0014446131</internalNodes>
          <leafValues>0.049892925 -0.48887885</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.01800618</internalNodes>
          <leafValues>0.06973981 -0.35568914</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.0026240144</internalNodes>
          <leafValues>-0.17952186 0.14341196</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.0070163156</internalNodes>
          <leafValues>-0.434173 0.049779784</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.035890866</internalNodes>
          <leafValues>-0.06734501 0.45495543</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.009160108</internalNodes>
          <leafValues>0.06490525 -0.44047254</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.014510542</internalNodes>
          <leafValues>0.24825698 -0.0867571</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.009303424</internalNodes>
          <leafValues>-0.070502274 0.35154283</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.009018444</internalNodes>
          <leafValues>-0.3418149 0.060734794</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.0002776193</internalNodes>
          <leafValues>0.25015756 -0.08028748</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.00010901234</internalNodes>
          <leafValues>0.07146628 -0.24594764</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.008374903</internalNodes>
          <leafValues>-0.2836955 0.06445228</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.008625116</internalNodes>
          <leafValues>-0.06321897 0.28521806</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.02837013</internalNodes>
          <leafValues>-0.118913166 0.14548814</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.0057602418</internalNodes>
          <leafValues>0.22262993 -0.108931385</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.0203638</internalNodes>
          <leafValues>0.33170763 -0.06608721</leafValues></_>
        <_>
          <internalNodes>0 -1 816 0.00804623</internalNodes>
          <leafValues>0.03302856 -0.69098127</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.006096701</internalNodes>
          <leafValues>-0.091754146 0.1840899</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.0032505705</internalNodes>
          <leafValues>0.17937817 -0.110937424</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.00046578993</internalNodes>
          <leafValues>-0.19615296 0.091805965</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.0049899677</internalNodes>
          <leafValues>-0.46317604 0.03495223</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.010762859</internalNodes>
          <leafValues>0.07322339 -0.21851042</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.27553773</internalNodes>
          <leafValues>-0.035716794 0.5049168</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.0026112865</internalNodes>
          <leafValues>0.11764006 -0.15215534</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.00037931817</internalNodes>
          <leafValues>-0.064268485 0.25583875</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.002918539</internalNodes>
          <leafValues>-0.48146132 0.035236098</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 3.677836e-05</internalNodes>
          <leafValues>-0.10948127 0.15559459</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.5186466</internalNodes>
          <leafValues>0.04760553 -0.34774247</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 0.0065410603</internalNodes>
          <leafValues>-0.063596234 0.2473726</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.16694087</internalNodes>
          <leafValues>-0.020545064 0.7204559</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.0036739889</internalNodes>
          <leafValues>-0.16332613 0.101361</leafValues></_>
        <_>
          <internalNodes>0 -1 935 3.2644297e-05</internalNodes>
          <leafValues>-0.1287102 0.11901077</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.0012554475</internalNodes>
          <leafValues>-0.17259523 0.10719205</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.05760579</internalNodes>
          <leafValues>0.056408253 -0.2916588</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.12564954</internalNodes>
          <leafValues>-0.03252831 0.5108672</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.004345106</internalNodes>
          <leafValues>0.026990011 -0.5785628</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.0005385098</internalNodes>
          <leafValues>0.30089548 -0.053906977</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.0043570613</internalNodes>
          <leafValues>0.02352647 -0.6935692</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.010775279</internalNodes>
          <leafValues>0.3178308 -0.049796626</leafValues></_>
        <_>
          <internalNodes>0 -1 924 0.0055652056</internalNodes>
          <leafValues>0.036124263 -0.4227143</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0035657263</internalNodes>
          <leafValues>-0.1044922 0.15440267</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.29601312</internalNodes>
          <leafValues>0.30645004 -0.050009698</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.05665647</internalNodes>
          <leafValues>-0.02873374 0.49925828</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.556998</internalNodes>
          <leafValues>0.55272084 -0.022142753</leafValues></_>
        <_>
          <internalNodes>0 -1 929 4.502176e-05</internalNodes>
          <leafValues>-0.10730463 0.1583951</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0064630746</internalNodes>
          <leafValues>-0.09121926 0.1505536</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.02313852</internalNodes>
          <leafValues>0.026662871 -0.6471129</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.00046295288</internalNodes>
          <leafValues>0.12555094 -0.12924999</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -5.058427e-05</internalNodes>
          <leafValues>0.08311933 -0.19109216</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0005849005</internalNodes>
          <leafValues>0.33304313 -0.048417628</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.034868103</internalNodes>
          <leafValues>-0.24506845 0.06784781</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.005589759</internalNodes>
          <leafValues>-0.37108898 0.036072697</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0011978113</internalNodes>
          <leafValues>-0.11669946 0.1187578</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.045140147</internalNodes>
          <leafValues>-0.12329231 0.1259007</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.01783796</internalNodes>
          <leafValues>0.18091111 -0.08469881</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.15618847</internalNodes>
          <leafValues>0.040419593 -0.40065467</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.0060694427</internalNodes>
          <leafValues>-0.8337539 0.015927315</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0004532303</internalNodes>
          <leafValues>0.25464818 -0.05754914</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0038369047</internalNodes>
          <leafValues>0.023654122 -0.65803033</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.017502088</internalNodes>
          <leafValues>-0.06208605 0.2227571</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.13833538</internalNodes>
          <leafValues>0.018062502 -0.70722127</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.02427708</internalNodes>
          <leafValues>-0.34778568 0.033300363</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -4.493292e-05</internalNodes>
          <leafValues>0.08697249 -0.15707995</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.0049748924</internalNodes>
          <leafValues>0.32306784 -0.049303386</leafValues></_>
        <_>
          <internalNodes>0 -1 896 4.228465e-05</internalNodes>
          <leafValues>-0.14592633 0.094105676</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.0023703035</internalNodes>
          <leafValues>0.042744804 -0.2862857</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.00038006168</internalNodes>
          <leafValues>-0.059559997 0.22198212</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00034237</internalNodes>
          <leafValues>0.21329291 -0.05964125</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.003180218</internalNodes>
          <leafValues>-0.23917985 0.058476485</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.009581929</internalNodes>
          <leafValues>0.09282954 -0.1641161</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.0019292007</internalNodes>
          <leafValues>-0.10466738 0.14281303</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.029766247</internalNodes>
          <leafValues>-0.3537347 0.03668427</leafValues></_>
        <_>
          <internalNodes>0 -1 437 3.882054e-05</internalNodes>
          <leafValues>-0.12369198 0.11183344</leafValues></_>
        <_>
          <internalNodes>0 -1 791 0.006204687</internalNodes>
          <leafValues>0.044128723 -0.3093221</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.011691695</internalNodes>
          <leafValues>0.31781498 -0.048589356</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0032196594</internalNodes>
          <leafValues>-0.21480647 0.06747592</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.001377672</internalNodes>
          <leafValues>0.11305928 -0.12276142</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.044282563</internalNodes>
          <leafValues>0.23692082 -0.055055216</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.0050242003</internalNodes>
          <leafValues>0.044660877 -0.30275726</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.19185281</internalNodes>
          <leafValues>0.6978911 -0.02220879</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.00039166983</internalNodes>
          <leafValues>0.114365384 -0.11426786</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.53097856</internalNodes>
          <leafValues>0.79983467 -0.017610759</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.045010544</internalNodes>
          <leafValues>-0.012379727 0.7524882</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>94</maxWeakCount>
      <stageThreshold>-1.0964493</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 558 -0.013181874</internalNodes>
          <leafValues>0.310007 -0.2154496</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.01563745</internalNodes>
          <leafValues>0.26797944 -0.2586476</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.014514837</internalNodes>
          <leafValues>-0.34163988 0.1203818</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.0020869398</internalNodes>
          <leafValues>0.120292604 -0.31829327</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.011823584</internalNodes>
          <leafValues>-0.19199692 0.14356236</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.037303098</internalNodes>
          <leafValues>-0.11396296 0.23542298</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 1.350496e-05</internalNodes>
          <leafValues>-0.15222235 0.24562177</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.015698295</internalNodes>
          <leafValues>-0.116276875 0.25583556</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.005845803</internalNodes>
          <leafValues>0.06028873 -0.50138056</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0057524107</internalNodes>
          <leafValues>-0.560959 0.033227522</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.0046137245</internalNodes>
          <leafValues>0.06612342 -0.29520884</leafValues></_>
        <_>
          <internalNodes>0 -1 764 3.8758415e-05</internalNodes>
          <leafValues>-0.13706918 0.13986321</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.0017236128</internalNodes>
          <leafValues>-0.24779166 0.07552209</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.1181446</internalNodes>
          <leafValues>0.039663 -0.46426177</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.019195445</internalNodes>
          <leafValues>0.30488947 -0.060139664</leafValues></_>
        <_>
          <internalNodes>0 -1 629 -0.008715233</internalNodes>
          <leafValues>0.09400026 -0.1893653</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.010218095</internalNodes>
          <leafValues>-0.055042103 0.35757113</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.0008423182</internalNodes>
          <leafValues>-0.18978259 0.10083014</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.012198671</internalNodes>
          <leafValues>0.065886766 -0.21665645</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.5208802</internalNodes>
          <leafValues>0.55283165 -0.033749245</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.0031082248</internalNodes>
          <leafValues>-0.17730232 0.10010705</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.018073373</internalNodes>
          <leafValues>0.24666995 -0.06534794</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.0063021616</internalNodes>
          <leafValues>-0.09796199 0.17865558</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.01023361</internalNodes>
          <leafValues>0.091979355 -0.15697002</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.0018623378</internalNodes>
          <leafValues>-0.14231461 0.11303772</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -6.941593e-05</internalNodes>
          <leafValues>0.1463638 -0.123056665</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.0062468722</internalNodes>
          <leafValues>-0.053554356 0.2658598</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.01337433</internalNodes>
          <leafValues>0.14324671 -0.11504309</leafValues></_>
        <_>
          <internalNodes>0 -1 899 4.0933668e-05</internalNodes>
          <leafValues>-0.097881965 0.17873694</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.0075818305</internalNodes>
          <leafValues>0.08539613 -0.18209751</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.0101204505</internalNodes>
          <leafValues>-0.31015864 0.044219486</leafValues></_>
        <_>
          <internalNodes>0 -1 648 0.0017260474</internalNodes>
          <leafValues>-0.25843158 0.062137444</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 0.00033989095</internalNodes>
          <leafValues>-0.06894233 0.2176934</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.006763757</internalNodes>
          <leafValues>-0.2801566 0.052787885</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.04032433</internalNodes>
          <leafValues>0.35498896 -0.046798717</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.52075577</internalNodes>
          <leafValues>0.47358805 -0.031575747</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.01575283</internalNodes>
          <leafValues>-0.072998695 0.20506074</leafValues></_>
        <_>
          <internalNodes>0 -1 649 -0.013560645</internalNodes>
          <leafValues>0.23706676 -0.068992384</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.040113587</internalNodes>
          <leafValues>0.32340294 -0.04636273</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.0004368427</internalNodes>
          <leafValues>-0.13866606 0.14241588</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.0039027366</internalNodes>
          <leafValues>0.049371697 -0.30736467</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.03916397</internalNodes>
          <leafValues>0.5416853 -0.031038802</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.0020515579</internalNodes>
          <leafValues>0.056786172 -0.296704</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.0004452899</internalNodes>
          <leafValues>-0.06206376 0.24562272</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.015689373</internalNodes>
          <leafValues>-0.6866867 0.022670925</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.0067905467</internalNodes>
          <leafValues>-0.52572817 0.023531802</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.003586926</internalNodes>
          <leafValues>0.027223712 -0.47956082</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.03397178</internalNodes>
          <leafValues>0.2915584 -0.04740345</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.012431351</internalNodes>
          <leafValues>-0.7828036 0.017841619</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.0002988599</internalNodes>
          <leafValues>0.20683984 -0.065400004</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 0.0010097034</internalNodes>
          <leafValues>0.05291475 -0.26653618</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.023313642</internalNodes>
          <leafValues>-0.046149023 0.28145844</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.009398673</internalNodes>
          <leafValues>0.02044085 -0.7633719</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.12427106</internalNodes>
          <leafValues>0.7527134 -0.020758538</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.009263391</internalNodes>
          <leafValues>0.028317591 -0.5326911</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.013516029</internalNodes>
          <leafValues>0.14950866 -0.08643974</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.004202827</internalNodes>
          <leafValues>0.14004421 -0.0996487</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.03238503</internalNodes>
          <leafValues>0.5284644 -0.029128179</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.017778367</internalNodes>
          <leafValues>0.025850035 -0.5702989</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.0017748303</internalNodes>
          <leafValues>-0.30661482 0.039012488</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.004254169</internalNodes>
          <leafValues>0.033582237 -0.3823905</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.00040208135</internalNodes>
          <leafValues>0.23746195 -0.057501957</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 -0.0006840461</internalNodes>
          <leafValues>-0.1279735 0.09928828</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 -0.005174667</internalNodes>
          <leafValues>-0.6011068 0.023312565</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.0002645027</internalNodes>
          <leafValues>-0.06440685 0.2020053</leafValues></_>
        <_>
          <internalNodes>0 -1 884 -0.003568054</internalNodes>
          <leafValues>-0.578028 0.023457188</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.0059625455</internalNodes>
          <leafValues>-0.04247402 0.30030587</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.0024366295</internalNodes>
          <leafValues>0.050487585 -0.26743242</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.007472302</internalNodes>
          <leafValues>-0.3006074 0.05025384</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -3.82742e-05</internalNodes>
          <leafValues>0.08204509 -0.1566918</leafValues></_>
        <_>
          <internalNodes>0 -1 994 0.06511393</internalNodes>
          <leafValues>-0.031005824 0.4662944</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.0058847433</internalNodes>
          <leafValues>0.018499663 -0.79129064</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.00044603343</internalNodes>
          <leafValues>0.21519029 -0.060898066</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.004835368</internalNodes>
          <leafValues>0.037840318 -0.3615456</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.005403043</internalNodes>
          <leafValues>0.014661089 -0.7309573</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.00097114407</internalNodes>
          <leafValues>0.08667052 -0.14795643</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.0036183796</internalNodes>
          <leafValues>0.14242609 -0.09075687</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.0066929804</internalNodes>
          <leafValues>-0.14568567 0.10663934</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.054302774</internalNodes>
          <leafValues>0.509782 -0.027092662</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.00041441165</internalNodes>
          <leafValues>-0.049576167 0.2493987</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.023522839</internalNodes>
          <leafValues>-0.5180273 0.024653368</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.0036775079</internalNodes>
          <leafValues>-0.315691 0.03868183</leafValues></_>
        <_>
          <internalNodes>0 -1 552 0.012008832</internalNodes>
          <leafValues>-0.049858786 0.25662932</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.005886972</internalNodes>
          <leafValues>0.021210965 -0.6348677</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -3.854299e-05</internalNodes>
          <leafValues>0.16071913 -0.08237425</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.01140804</internalNodes>
          <leafValues>-0.3006899 0.04077324</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.20367864</internalNodes>
          <leafValues>0.69735754 -0.024326483</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.0001977952</internalNodes>
          <leafValues>-0.12014816 0.11345471</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -7.4447686e-05</internalNodes>
          <leafValues>0.062195443 -0.21150556</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.009061547</internalNodes>
          <leafValues>0.061388526 -0.20708814</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.02763167</internalNodes>
          <leafValues>0.24763666 -0.058190502</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.01277432</internalNodes>
          <leafValues>0.42921692 -0.028909013</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.0008563184</internalNodes>
          <leafValues>-0.032428853 0.35614496</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0022567986</internalNodes>
          <leafValues>-0.24279451 0.05379311</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>98</maxWeakCount>
      <stageThreshold>-1.0723417</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1086 -0.0077586737</internalNodes>
          <leafValues>0.22381823 -0.29236022</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.0022878197</internalNodes>
          <leafValues>-0.3269456 0.13487783</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.0037623993</internalNodes>
          <leafValues>-0.1875934 0.25852066</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0152651295</internalNodes>
          <leafValues>0.19752707 -0.18637177</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 0.0071834847</internalNodes>
          <leafValues>0.07339399 -0.39062247</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0019704155</internalNodes>
          <leafValues>-0.31418023 0.08903893</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.014273882</internalNodes>
          <leafValues>0.22264768 -0.12044003</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.008575892</internalNodes>
          <leafValues>0.092717364 -0.24913579</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.049608853</internalNodes>
          <leafValues>-0.112706274 0.32728034</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 3.8788516e-05</internalNodes>
          <leafValues>-0.11461399 0.18800938</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0204864</internalNodes>
          <leafValues>0.22132711 -0.096020125</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.0111531345</internalNodes>
          <leafValues>0.23252483 -0.083809294</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.017016774</internalNodes>
          <leafValues>-0.37052304 0.061091833</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.0027718905</internalNodes>
          <leafValues>0.05180204 -0.3804412</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.0077431044</internalNodes>
          <leafValues>-0.08939694 0.19900455</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0023668653</internalNodes>
          <leafValues>-0.26820043 0.06954293</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.060215272</internalNodes>
          <leafValues>0.06246148 -0.2641082</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0010923387</internalNodes>
          <leafValues>-0.14089924 0.121795386</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.0115192905</internalNodes>
          <leafValues>-0.07562137 0.19332893</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.005053218</internalNodes>
          <leafValues>-0.28122345 0.057228908</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.049288727</internalNodes>
          <leafValues>-0.19226183 0.08838366</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.009792959</internalNodes>
          <leafValues>0.16006552 -0.11035766</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.009919808</internalNodes>
          <leafValues>0.084910296 -0.22502372</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.069951475</internalNodes>
          <leafValues>-0.3737106 0.040207986</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.009945017</internalNodes>
          <leafValues>0.2570492 -0.058767248</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.003453868</internalNodes>
          <leafValues>-0.29878715 0.055557024</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.013399009</internalNodes>
          <leafValues>-0.226649 0.05853657</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -3.8310405e-05</internalNodes>
          <leafValues>0.12645812 -0.10783259</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00042822765</internalNodes>
          <leafValues>-0.05769671 0.23772219</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.0023563672</internalNodes>
          <leafValues>0.05661777 -0.2422306</leafValues></_>
        <_>
          <internalNodes>0 -1 436 0.000936821</internalNodes>
          <leafValues>-0.08864597 0.16060057</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.013599598</internalNodes>
          <leafValues>-0.14216623 0.11750802</leafValues></_>
        <_>
          <internalNodes>0 -1 909 0.004628523</internalNodes>
          <leafValues>0.037330974 -0.36089543</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.0005200435</internalNodes>
          <leafValues>0.3324737 -0.047621988</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.003305213</internalNodes>
          <leafValues>-0.738595 0.020838514</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.001273959</internalNodes>
          <leafValues>0.106567286 -0.1236441</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0024225693</internalNodes>
          <leafValues>-0.11859318 0.11599428</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.003215715</internalNodes>
          <leafValues>0.050059393 -0.25063875</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 3.7361235e-05</internalNodes>
          <leafValues>-0.102667846 0.13580547</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.0039596027</internalNodes>
          <leafValues>0.048429642 -0.30030754</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.00029132902</internalNodes>
          <leafValues>0.22182025 -0.066384286</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.024404736</internalNodes>
          <leafValues>-0.5874631 0.026454568</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.0022092713</internalNodes>
          <leafValues>-0.12149712 0.11458818</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.0036508632</internalNodes>
          <leafValues>0.27639592 -0.058953647</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.005704316</internalNodes>
          <leafValues>0.042485584 -0.31463096</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.004915622</internalNodes>
          <leafValues>-0.26111838 0.060090844</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.00037278287</internalNodes>
          <leafValues>-0.05979694 0.23560603</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0005443052</internalNodes>
          <leafValues>0.09482445 -0.14651239</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.0087458845</internalNodes>
          <leafValues>-0.64107466 0.01862902</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.0043038065</internalNodes>
          <leafValues>0.36979815 -0.037863545</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.006555479</internalNodes>
          <leafValues>-0.08971356 0.15132777</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0030440923</internalNodes>
          <leafValues>-0.064974666 0.24515283</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.0029104254</internalNodes>
          <leafValues>0.049572073 -0.30167133</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.0007529539</internalNodes>
          <leafValues>0.09857996 -0.13432921</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.0026743242</internalNodes>
          <leafValues>-0.41825962 0.03227167</leafValues></_>
        <_>
          <internalNodes>0 -1 969 4.270165e-05</internalNodes>
          <leafValues>-0.08500178 0.15056278</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.046830617</internalNodes>
          <leafValues>0.2514299 -0.055466108</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.004582086</internalNodes>
          <leafValues>0.083687805 -0.15180467</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.009821059</internalNodes>
          <leafValues>0.2307776 -0.06331973</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.51802087</internalNodes>
          <leafValues>-0.020380557 0.572575</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.0027120055</internalNodes>
          <leafValues>-0.047769684 0.25337604</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.5688559</internalNodes>
          <leafValues>0.32663035 -0.03903906</leafValues></_>
        <_>
          <internalNodes>0 -1 871 0.00055033725</internalNodes>
          <leafValues>-0.043512717 0.3010807</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.014126851</internalNodes>
          <leafValues>0.31869328 -0.034750674</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.0040161563</internalNodes>
          <leafValues>0.054065354 -0.3036556</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.035821777</internalNodes>
          <leafValues>0.21917675 -0.05639433</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 3.2674376e-05</internalNodes>
          <leafValues>-0.11627264 0.11292896</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.0044361623</internalNodes>
          <leafValues>0.025240244 -0.5344138</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.004564169</internalNodes>
          <leafValues>0.18024877 -0.06401827</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.0030686418</internalNodes>
          <leafValues>0.038113177 -0.29811847</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.00052874594</internalNodes>
          <leafValues>-0.045838833 0.25158983</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.006753776</internalNodes>
          <leafValues>0.026809199 -0.4528919</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.00065433956</internalNodes>
          <leafValues>-0.066222265 0.16911526</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.0057007917</internalNodes>
          <leafValues>0.02975804 -0.39875433</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.015559544</internalNodes>
          <leafValues>0.47070548 -0.026318787</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.027135402</internalNodes>
          <leafValues>-0.13761254 0.11461007</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.004361868</internalNodes>
          <leafValues>-0.31738716 0.034175955</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0136501575</internalNodes>
          <leafValues>-0.43958473 0.025193391</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.0068794033</internalNodes>
          <leafValues>-0.055368103 0.21473646</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.0061807493</internalNodes>
          <leafValues>-0.8953319 0.016028795</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.00867482</internalNodes>
          <leafValues>0.31891367 -0.039334837</leafValues></_>
        <_>
          <internalNodes>0 -1 872 0.0037848637</internalNodes>
          <leafValues>0.015755862 -0.7804062</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.11900064</internalNodes>
          <leafValues>-0.02416573 0.55851465</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.012664197</internalNodes>
          <leafValues>0.07983296 -0.1512515</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.00034643622</internalNodes>
          <leafValues>-0.060520142 0.22100127</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.0007408548</internalNodes>
          <leafValues>0.087431684 -0.13800688</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.0009084522</internalNodes>
          <leafValues>-0.073228545 0.15842544</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.00019793151</internalNodes>
          <leafValues>0.055430908 -0.20674457</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.4989705</internalNodes>
          <leafValues>0.41566613 -0.030313974</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.012359114</internalNodes>
          <leafValues>0.18592899 -0.06823534</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.0005022447</internalNodes>
          <leafValues>-0.044579122 0.2658865</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.02034071</internalNodes>
          <leafValues>-0.060479037 0.194971</leafValues></_>
        <_>
          <internalNodes>0 -1 608 3.5441673e-05</internalNodes>
          <leafValues>-0.12723823 0.10212625</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.005927909</internalNodes>
          <leafValues>0.016319657 -0.7885026</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.21870446</internalNodes>
          <leafValues>0.40857998 -0.032526437</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.004615265</internalNodes>
          <leafValues>-0.71398324 0.018466955</leafValues></_>
        <_>
          <internalNodes>0 -1 921 4.411531e-05</internalNodes>
          <leafValues>-0.112427086 0.09858791</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.004913603</internalNodes>
          <leafValues>-0.72626996 0.016053239</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1638536</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 366 -0.01686945</internalNodes>
          <leafValues>0.22096986 -0.2846839</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.0064182524</internalNodes>
          <leafValues>0.12041763 -0.36817953</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.0057555754</internalNodes>
          <leafValues>-0.19021517 0.20628957</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.12864771</internalNodes>
          <leafValues>-0.28777525 0.084507346</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.013399366</internalNodes>
          <leafValues>0.11061346 -0.31610233</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.0038798852</internalNodes>
          <leafValues>-0.22766297 0.12496017</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.034516193</internalNodes>
          <leafValues>-0.39607957 0.06658694</leafValues></_>
        <_>
          <internalNodes>0 -1 326 3.3549608e-05</internalNodes>
          <leafValues>-0.14762843 0.13204284</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.005312193</internalNodes>
          <leafValues>0.21499723 -0.09167906</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.0051543517</internalNodes>
          <leafValues>0.1714944 -0.10433167</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.00345613</internalNodes>
          <leafValues>-0.21300274 0.10646127</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.00053608255</internalNodes>
          <leafValues>-0.113138 0.14760837</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.043588534</internalNodes>
          <leafValues>-0.0104138125 0.6091276</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.00095308333</internalNodes>
          <leafValues>0.044632673 -0.38653523</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.012107539</internalNodes>
          <leafValues>-0.05154515 0.31871244</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0010077804</internalNodes>
          <leafValues>-0.11787515 0.13279758</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0018826907</internalNodes>
          <leafValues>-0.17648433 0.077258445</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.0500152</internalNodes>
          <leafValues>0.038373455 -0.32829234</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.003111309</internalNodes>
          <leafValues>-0.36862776 0.0391269</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.0018164236</internalNodes>
          <leafValues>0.058396187 -0.21210036</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0029206388</internalNodes>
          <leafValues>-0.3567434 0.037925713</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 -0.0004057852</internalNodes>
          <leafValues>0.2891792 -0.050251693</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.004348643</internalNodes>
          <leafValues>-0.40401235 0.03656776</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.00038464012</internalNodes>
          <leafValues>0.22237274 -0.05784865</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.004831249</internalNodes>
          <leafValues>0.026860472 -0.50444597</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0009840379</internalNodes>
          <leafValues>0.103710465 -0.114528425</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.0035583018</internalNodes>
          <leafValues>-0.101635635 0.11164012</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.002020083</internalNodes>
          <leafValues>0.12339356 -0.11161171</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.0005644943</internalNodes>
          <leafValues>-0.04088535 0.29016083</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.0040742825</internalNodes>
          <leafValues>0.017463362 -0.804818</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0038476903</internalNodes>
          <leafValues>-0.29400843 0.036354367</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.0063602296</internalNodes>
          <leafValues>-0.06794869 0.18222846</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 1.2510548e-05</internalNodes>
          <leafValues>-0.091797054 0.13866508</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.0009054672</internalNodes>
          <leafValues>-0.17026646 0.07902113</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.03395518</internalNodes>
          <leafValues>-0.29932195 0.036638062</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.009993654</internalNodes>
          <leafValues>0.1442837 -0.102294035</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 -0.00045834098</internalNodes>
          <leafValues>0.26775032 -0.043152157</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 -0.010203044</internalNodes>
          <leafValues>-0.7961442 0.015464717</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.00094271824</internalNodes>
          <leafValues>-0.20540878 0.05142328</leafValues></_>
        <_>
          <internalNodes>0 -1 997 0.014045348</internalNodes>
          <leafValues>-0.06906628 0.20487455</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.0011165016</internalNodes>
          <leafValues>-0.11707128 0.09599932</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.002096332</internalNodes>
          <leafValues>0.063616656 -0.20649073</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.014524602</internalNodes>
          <leafValues>-0.029109092 0.4254126</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.0026359642</internalNodes>
          <leafValues>-0.32709858 0.037755605</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.0005825645</internalNodes>
          <leafValues>0.048385017 -0.22718196</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.004167501</internalNodes>
          <leafValues>-0.11180909 0.10561257</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.2883434</internalNodes>
          <leafValues>0.5787281 -0.026132314</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.008180555</internalNodes>
          <leafValues>0.055657953 -0.21250689</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.00025290635</internalNodes>
          <leafValues>-0.0833891 0.16300073</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 0.0029245347</internalNodes>
          <leafValues>0.026502408 -0.5233787</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.0056632794</internalNodes>
          <leafValues>-0.89425176 0.00897041</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.00031573942</internalNodes>
          <leafValues>-0.054094102 0.21306929</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.0025868632</internalNodes>
          <leafValues>0.01719142 -0.70362777</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0068993038</internalNodes>
          <leafValues>0.01543332 -0.62013596</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.00049804774</internalNodes>
          <leafValues>0.2747909 -0.043731194</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.00027711433</internalNodes>
          <leafValues>0.07492923 -0.156282</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 0.010564454</internalNodes>
          <leafValues>-0.05168475 0.22032033</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.0029310265</internalNodes>
          <leafValues>-0.39770597 0.030308975</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.0059776194</internalNodes>
          <leafValues>0.13151476 -0.087005295</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.0012830258</internalNodes>
          <leafValues>0.046816055 -0.21952604</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 3.964755e-05</internalNodes>
          <leafValues>-0.093612745 0.116473794</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.016777854</internalNodes>
          <leafValues>0.17763142 -0.067103304</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -3.229828e-05</internalNodes>
          <leafValues>0.1149286 -0.09602895</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -3.4309305e-05</internalNodes>
          <leafValues>0.113685265 -0.095795475</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.009613757</internalNodes>
          <leafValues>-0.031406667 0.36713183</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.008199075</internalNodes>
          <leafValues>0.15337427 -0.07375335</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.008577375</internalNodes>
          <leafValues>0.01758605 -0.6307112</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.00012766483</internalNodes>
          <leafValues>0.13605432 -0.0798921</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.2639175</internalNodes>
          <leafValues>0.5464809 -0.019208651</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 -0.00066370715</internalNodes>
          <leafValues>0.27137613 -0.04147194</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.0024863726</internalNodes>
          <leafValues>0.039809268 -0.28416148</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.21095677</internalNodes>
          <leafValues>-0.014789223 0.83263063</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.04184778</internalNodes>
          <leafValues>0.021609137 -0.63467205</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.014471183</internalNodes>
          <leafValues>0.12161404 -0.08802042</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0027177949</internalNodes>
          <leafValues>-0.18101841 0.07280386</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.025587495</internalNodes>
          <leafValues>0.2702368 -0.045319825</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.0064701755</internalNodes>
          <leafValues>0.015241792 -0.8904298</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.017807823</internalNodes>
          <leafValues>-0.0600776 0.18074945</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.034311306</internalNodes>
          <leafValues>-0.077879205 0.18542463</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.08421085</internalNodes>
          <leafValues>0.018926006 -0.5698404</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -3.386906e-05</internalNodes>
          <leafValues>0.11899414 -0.08851298</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.0008800834</internalNodes>
          <leafValues>-0.14180775 0.0735863</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.0023678811</internalNodes>
          <leafValues>-0.20631732 0.050849278</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.00039992522</internalNodes>
          <leafValues>0.21312305 -0.04847287</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.0081505235</internalNodes>
          <leafValues>0.012674722 -0.8149839</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.008509984</internalNodes>
          <leafValues>-0.5210039 0.015776828</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.007847611</internalNodes>
          <leafValues>-0.047520798 0.2132273</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.00892721</internalNodes>
          <leafValues>0.15521352 -0.09101188</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.015861265</internalNodes>
          <leafValues>-0.4463166 0.022566125</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 0.00058984617</internalNodes>
          <leafValues>-0.0488471 0.2142033</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.0027095939</internalNodes>
          <leafValues>-0.5788501 0.019342514</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.00062245125</internalNodes>
          <leafValues>0.3125032 -0.037809625</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0021157628</internalNodes>
          <leafValues>0.053653892 -0.2171621</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.060946297</internalNodes>
          <leafValues>0.84075016 -0.011934612</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.0051936475</internalNodes>
          <leafValues>-0.3527487 0.034440883</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.07101207</internalNodes>
          <leafValues>0.008214072 -1.</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.0032655855</internalNodes>
          <leafValues>0.014789946 -0.5002773</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.5943649</internalNodes>
          <leafValues>0.030524226 -0.28790477</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 0.0032755355</internalNodes>
          <leafValues>-0.081246056 0.1492643</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.018548833</internalNodes>
          <leafValues>0.17875046 -0.07081558</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1327617</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 881 -0.003585416</internalNodes>
          <leafValues>0.24337205 -0.22912966</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.016767608</internalNodes>
          <leafValues>0.27095556 -0.16023652</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.008005157</internalNodes>
          <leafValues>-0.25564498 0.1320254</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.0007876911</internalNodes>
          <leafValues>0.07140745 -0.3549221</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.0053243674</internalNodes>
          <leafValues>0.077615544 -0.33040833</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.019130457</internalNodes>
          <leafValues>-0.16668335 0.17395736</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.00857171</internalNodes>
          <leafValues>-0.29773512 0.053930044</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -4.8426147e-05</internalNodes>
          <leafValues>0.20991303 -0.088767774</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.028555015</internalNodes>
          <leafValues>-0.095491156 0.25207332</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.010610988</internalNodes>
          <leafValues>-0.059473526 0.23068209</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.00450207</internalNodes>
          <leafValues>-0.28214654 0.076095425</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.0065354137</internalNodes>
          <leafValues>0.035841465 -0.35008055</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.006087291</internalNodes>
          <leafValues>-0.094461724 0.18265328</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.0082069</internalNodes>
          <leafValues>0.0949192 -0.19417398</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.0017547037</internalNodes>
          <leafValues>-0.19959137 0.09256967</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.007354173</internalNodes>
          <leafValues>0.07626312 -0.19841462</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.0021083974</internalNodes>
          <leafValues>0.11442781 -0.163682</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.01031938</internalNodes>
          <leafValues>-0.32823977 0.05462739</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.00043260277</internalNodes>
          <leafValues>0.27630606 -0.051766045</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.00037668552</internalNodes>
          <leafValues>-0.05679053 0.25820738</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.0032232832</internalNodes>
          <leafValues>-0.22845161 0.064764045</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 2.509284e-05</internalNodes>
          <leafValues>-0.09850471 0.14494552</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.17700714</internalNodes>
          <leafValues>-0.04690349 0.34127933</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -3.8622813e-05</internalNodes>
          <leafValues>0.11442254 -0.13075295</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.014388396</internalNodes>
          <leafValues>0.14807707 -0.091117874</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0013058165</internalNodes>
          <leafValues>-0.16816865 0.092613526</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.0020535234</internalNodes>
          <leafValues>0.26846898 -0.05629361</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 0.0003937207</internalNodes>
          <leafValues>-0.05260382 0.21539435</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.000353617</internalNodes>
          <leafValues>-0.1489993 0.07880898</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.0037446485</internalNodes>
          <leafValues>0.038465757 -0.30531847</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.014374511</internalNodes>
          <leafValues>0.04634837 -0.23448765</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.0021104668</internalNodes>
          <leafValues>-0.16402626 0.069245756</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.003512437</internalNodes>
          <leafValues>0.062266648 -0.20076823</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.00031038755</internalNodes>
          <leafValues>-0.058252487 0.22133736</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 4.755961e-05</internalNodes>
          <leafValues>-0.1061717 0.11672152</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00273795</internalNodes>
          <leafValues>-0.25083798 0.04270297</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 -0.008603499</internalNodes>
          <leafValues>0.10982594 -0.10150363</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.0031754002</internalNodes>
          <leafValues>-0.07011301 0.20549369</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 -0.0087609235</internalNodes>
          <leafValues>-0.6682901 0.023775347</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.0002713683</internalNodes>
          <leafValues>-0.06502544 0.18146682</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.006918231</internalNodes>
          <leafValues>0.027783323 -0.47915906</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -3.957718e-05</internalNodes>
          <leafValues>0.106738016 -0.10121642</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.007655179</internalNodes>
          <leafValues>-0.07031447 0.15738574</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.014791068</internalNodes>
          <leafValues>-0.042773776 0.25378984</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.0040544546</internalNodes>
          <leafValues>-0.36722425 0.032898605</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.0143064875</internalNodes>
          <leafValues>-0.08218315 0.15353516</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0071760556</internalNodes>
          <leafValues>-0.55327755 0.0214646</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.013686181</internalNodes>
          <leafValues>-0.055046685 0.21547773</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.291171</internalNodes>
          <leafValues>0.016847596 -0.7211138</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.005125014</internalNodes>
          <leafValues>-0.40620482 0.025026217</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.008949406</internalNodes>
          <leafValues>-0.7620618 0.012018638</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.00053333736</internalNodes>
          <leafValues>0.30840126 -0.04003874</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -3.7199803e-05</internalNodes>
          <leafValues>0.058281727 -0.19007978</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.0041549494</internalNodes>
          <leafValues>-0.06213577 0.20609969</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.0057023736</internalNodes>
          <leafValues>-0.6141092 0.019075437</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.0021024076</internalNodes>
          <leafValues>-0.126661 0.08149189</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.01983277</internalNodes>
          <leafValues>0.21263033 -0.061398134</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.00393375</internalNodes>
          <leafValues>-0.13143243 0.10333912</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.0753613</internalNodes>
          <leafValues>0.8169657 -0.0147463</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.025806917</internalNodes>
          <leafValues>0.048190508 -0.26277012</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.0004613946</internalNodes>
          <leafValues>-0.05455348 0.23266223</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0034828954</internalNodes>
          <leafValues>-0.6467003 0.021645477</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.12051427</internalNodes>
          <leafValues>-0.02873698 0.4820712</leafValues></_>
        <_>
          <internalNodes>0 -1 940 0.0129502565</internalNodes>
          <leafValues>-0.02644792 0.39292884</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0037767235</internalNodes>
          <leafValues>-0.24785265 0.04682457</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 0.0018606831</internalNodes>
          <leafValues>0.069851756 -0.15840109</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.003844901</internalNodes>
          <leafValues>0.039513435 -0.29751098</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.002601338</internalNodes>
          <leafValues>0.048476387 -0.21338466</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.005394031</internalNodes>
          <leafValues>-0.26887017 0.04022444</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.012359688</internalNodes>
          <leafValues>-0.04483699 0.25341496</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.003840621</internalNodes>
          <leafValues>-0.24699412 0.051507175</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.03975875</internalNodes>
          <leafValues>0.50278383 -0.025772661</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.004123199</internalNodes>
          <leafValues>-0.36681163 0.034367662</leafValues></_>
        <_>
          <internalNodes>0 -1 813 0.0004315023</internalNodes>
          <leafValues>-0.05615644 0.21224043</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.0027942546</internalNodes>
          <leafValues>-0.1847773 0.05684888</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.4042691</internalNodes>
          <leafValues>0.2848667 -0.0435264</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.17738706</internalNodes>
          <leafValues>-0.13873944 0.085362464</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.00018790399</internalNodes>
          <leafValues>0.0790131 -0.14814858</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.018038828</internalNodes>
          <leafValues>0.26894888 -0.043215256</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.045441188</internalNodes>
          <leafValues>0.018766642 -0.701872</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 0.0004401385</internalNodes>
          <leafValues>-0.05279837 0.20673001</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 2.9489356e-05</internalNodes>
          <leafValues>-0.09425708 0.1103933</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.0034115934</internalNodes>
          <leafValues>0.02615425 -0.36732343</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00021003532</internalNodes>
          <leafValues>-0.08918976 0.10883173</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.066785514</internalNodes>
          <leafValues>0.712863 -0.013428158</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.036556687</internalNodes>
          <leafValues>0.20873365 -0.044411656</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 -0.013169316</internalNodes>
          <leafValues>-0.4540369 0.026010366</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.0015477987</internalNodes>
          <leafValues>0.27384755 -0.039352715</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0015044119</internalNodes>
          <leafValues>0.04888521 -0.21865125</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.010097792</internalNodes>
          <leafValues>0.11451069 -0.09009894</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0021014647</internalNodes>
          <leafValues>-0.13735785 0.08425402</leafValues></_>
        <_>
          <internalNodes>0 -1 229 2.7722594e-05</internalNodes>
          <leafValues>-0.06767587 0.15730348</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 -0.0037600368</internalNodes>
          <leafValues>-0.6465372 0.016628355</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.00029466941</internalNodes>
          <leafValues>-0.08884725 0.10767497</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.005891128</internalNodes>
          <leafValues>-0.079908215 0.15108293</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.0019185778</internalNodes>
          <leafValues>0.10486021 -0.0999344</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.34424925</internalNodes>
          <leafValues>0.02162391 -0.48821163</leafValues></_>
        <_>
          <internalNodes>0 -1 848 9.073197e-05</internalNodes>
          <leafValues>-0.08359122 0.14320183</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.021770462</internalNodes>
          <leafValues>-0.72265965 0.016200176</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.0002797222</internalNodes>
          <leafValues>0.17834364 -0.060677767</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2042459</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 483 -0.031497955</internalNodes>
          <leafValues>0.22576901 -0.22230375</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.014617076</internalNodes>
          <leafValues>0.247226 -0.1438626</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.09601051</internalNodes>
          <leafValues>-0.26008594 0.104569204</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.016547862</internalNodes>
          <leafValues>0.122948356 -0.29596606</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.00456212</internalNodes>
          <leafValues>-0.13169208 0.20106971</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.012183659</internalNodes>
          <leafValues>-0.07984728 0.28992203</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.2733919</internalNodes>
          <leafValues>-0.08289691 0.3728003</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.0028002644</internalNodes>
          <leafValues>0.39498532 0.0022065695</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.028237306</internalNodes>
          <leafValues>0.27070308 -0.07403715</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.009423151</internalNodes>
          <leafValues>-0.36875778 0.03466492</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.009031812</internalNodes>
          <leafValues>0.08796727 -0.2445042</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.014818043</internalNodes>
          <leafValues>-0.13312791 0.12525637</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.007665897</internalNodes>
          <leafValues>0.112250544 -0.14755253</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.004371191</internalNodes>
          <leafValues>0.05333233 -0.29826257</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.0013446326</internalNodes>
          <leafValues>-0.14598615 0.101639695</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.029341001</internalNodes>
          <leafValues>0.25654358 -0.07301849</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.018092722</internalNodes>
          <leafValues>0.19293076 -0.06591357</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.00032147017</internalNodes>
          <leafValues>0.20215324 -0.065212265</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.014824383</internalNodes>
          <leafValues>-0.28626597 0.048684075</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -4.18446e-05</internalNodes>
          <leafValues>0.107298 -0.12107083</leafValues></_>
        <_>
          <internalNodes>0 -1 226 3.779211e-05</internalNodes>
          <leafValues>-0.10368108 0.13382421</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.040874034</internalNodes>
          <leafValues>0.62481195 -0.01830389</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -3.6440873e-05</internalNodes>
          <leafValues>0.11542618 -0.09617305</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.0045549376</internalNodes>
          <leafValues>-0.4109736 0.023755135</leafValues></_>
        <_>
          <internalNodes>0 -1 977 0.0049728067</internalNodes>
          <leafValues>-0.079751015 0.13699247</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.020867068</internalNodes>
          <leafValues>-0.23933494 0.05135068</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.06251413</internalNodes>
          <leafValues>0.012604245 -0.6833331</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -3.5773468e-05</internalNodes>
          <leafValues>0.122978546 -0.088816814</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0062960368</internalNodes>
          <leafValues>0.026896942 -0.46743307</leafValues></_>
        <_>
          <internalNodes>0 -1 198 3.619461e-05</internalNodes>
          <leafValues>-0.117592596 0.09577221</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.0005261958</internalNodes>
          <leafValues>-0.042616874 0.27115828</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.02846594</internalNodes>
          <leafValues>0.033603515 -0.37909603</leafValues></_>
        <_>
          <internalNodes>0 -1 655 8.491088e-05</internalNodes>
          <leafValues>-0.12768674 0.11067056</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0024696358</internalNodes>
          <leafValues>-0.36122775 0.031170947</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.0009595508</internalNodes>
          <leafValues>0.033329587 -0.34292084</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.07336779</internalNodes>
          <leafValues>-0.021901235 0.59460294</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.017513324</internalNodes>
          <leafValues>-0.034169417 0.30756783</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0005041044</internalNodes>
          <leafValues>0.17398751 -0.06660105</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.0030214423</internalNodes>
          <leafValues>-0.46289688 0.026576288</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 -4.121389e-05</internalNodes>
          <leafValues>0.107584834 -0.10230962</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.006055562</internalNodes>
          <leafValues>-0.43766764 0.02338689</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0008004112</internalNodes>
          <leafValues>0.38748616 -0.030054418</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.0019868338</internalNodes>
          <leafValues>0.036472276 -0.3020827</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.0016144507</internalNodes>
          <leafValues>0.029921575 -0.3649452</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0063335756</internalNodes>
          <leafValues>-0.18360035 0.057132192</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.00276053</internalNodes>
          <leafValues>0.04552498 -0.27000618</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.00046923163</internalNodes>
          <leafValues>0.24336646 -0.042571764</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -3.9241513e-05</internalNodes>
          <leafValues>0.11095697 -0.09716817</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0039030004</internalNodes>
          <leafValues>0.038036693 -0.32853764</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.0013007924</internalNodes>
          <leafValues>-0.23224527 0.04510914</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.006079262</internalNodes>
          <leafValues>0.22752509 -0.044598233</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.00058208534</internalNodes>
          <leafValues>0.07051898 -0.1608296</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.00019604672</internalNodes>
          <leafValues>0.07692248 -0.12624551</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.025902878</internalNodes>
          <leafValues>-0.20618631 0.05950848</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.12495778</internalNodes>
          <leafValues>0.45532438 -0.024915997</leafValues></_>
        <_>
          <internalNodes>0 -1 800 0.0003661496</internalNodes>
          <leafValues>-0.043695964 0.21756355</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.10065871</internalNodes>
          <leafValues>0.022119997 -0.45590267</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.011075925</internalNodes>
          <leafValues>-0.064420484 0.16719586</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.014837535</internalNodes>
          <leafValues>-0.030104786 0.32180458</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.005106363</internalNodes>
          <leafValues>0.029682025 -0.34047642</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.012068871</internalNodes>
          <leafValues>0.14111187 -0.078920394</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.0028850134</internalNodes>
          <leafValues>-0.1353373 0.097529955</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.00012659817</internalNodes>
          <leafValues>-0.073551044 0.14596859</leafValues></_>
        <_>
          <internalNodes>0 -1 647 -0.0026082732</internalNodes>
          <leafValues>-0.27096435 0.040326584</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 0.0020913305</internalNodes>
          <leafValues>-0.04824081 0.23252879</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 0.0066841505</internalNodes>
          <leafValues>0.023638232 -0.48116925</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 -0.0025837321</internalNodes>
          <leafValues>-0.23940577 0.037258446</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.011240518</internalNodes>
          <leafValues>-0.97407496 0.0065340796</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0045396327</internalNodes>
          <leafValues>-0.14262058 0.06286558</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.014701108</internalNodes>
          <leafValues>0.073016144 -0.14838928</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.051113263</internalNodes>
          <leafValues>-0.23466073 0.046563216</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.39002705</internalNodes>
          <leafValues>0.68829536 -0.017699081</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0030928734</internalNodes>
          <leafValues>0.050051697 -0.18243122</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.020069934</internalNodes>
          <leafValues>-0.020529501 0.53001124</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.009792524</internalNodes>
          <leafValues>0.3725001 -0.023197053</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.14072973</internalNodes>
          <leafValues>-0.014504628 0.6096871</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.005675035</internalNodes>
          <leafValues>0.021349048 -0.53843176</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.0020105676</internalNodes>
          <leafValues>0.11945529 -0.08391984</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.5952708</internalNodes>
          <leafValues>0.5486813 -0.020325014</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.0019967058</internalNodes>
          <leafValues>-0.36590457 0.030160869</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.022787664</internalNodes>
          <leafValues>0.2961686 -0.036990494</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.013043238</internalNodes>
          <leafValues>-0.110469714 0.09976299</leafValues></_>
        <_>
          <internalNodes>0 -1 974 -0.0006203118</internalNodes>
          <leafValues>0.2956966 -0.034126986</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -3.8032966e-05</internalNodes>
          <leafValues>0.071785636 -0.14016642</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.02461055</internalNodes>
          <leafValues>-0.020043192 0.57735294</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.025640268</internalNodes>
          <leafValues>0.11957606 -0.078049615</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.025322452</internalNodes>
          <leafValues>0.17337127 -0.061538227</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.0006954466</internalNodes>
          <leafValues>-0.030337108 0.31428295</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 0.0026745875</internalNodes>
          <leafValues>0.028347267 -0.36339408</leafValues></_>
        <_>
          <internalNodes>0 -1 733 0.0025849745</internalNodes>
          <leafValues>0.010781793 -0.82353014</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.027422976</internalNodes>
          <leafValues>-0.14638597 0.062429722</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0008768842</internalNodes>
          <leafValues>0.11597542 -0.094047695</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 0.00021064535</internalNodes>
          <leafValues>-0.05575944 0.16745457</leafValues></_>
        <_>
          <internalNodes>0 -1 985 0.004873229</internalNodes>
          <leafValues>0.030584518 -0.37126395</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.0018941107</internalNodes>
          <leafValues>-0.36020952 0.024918621</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -4.5684166e-05</internalNodes>
          <leafValues>0.093280114 -0.1031548</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.00020930119</internalNodes>
          <leafValues>0.16297336 -0.061662745</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.0046974057</internalNodes>
          <leafValues>-0.081711434 0.13425213</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.01189125</internalNodes>
          <leafValues>0.010909082 -0.8013559</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.02174713</internalNodes>
          <leafValues>-0.05147817 0.19248803</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0929716</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 632 -0.020865768</internalNodes>
          <leafValues>0.24934895 -0.1916129</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.011621836</internalNodes>
          <leafValues>0.110127755 -0.33358622</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.016230896</internalNodes>
          <leafValues>-0.16231062 0.16787305</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0107487105</internalNodes>
          <leafValues>0.24583176 -0.08082511</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.02463014</internalNodes>
          <leafValues>-0.4899935 -0.014480503</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.008143378</internalNodes>
          <leafValues>0.15432656 -0.16505335</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.009593529</internalNodes>
          <leafValues>-0.08201236 0.28438568</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.3502187</internalNodes>
          <leafValues>-0.06750601 0.5580849</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 0.0064039687</internalNodes>
          <leafValues>0.09540345 -0.2711838</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.012413672</internalNodes>
          <leafValues>0.07327438 -0.17706665</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.4769566</internalNodes>
          <leafValues>-0.4470737 0.059568893</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.00372783</internalNodes>
          <leafValues>0.07613547 -0.19028418</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.0040166155</internalNodes>
          <leafValues>0.02442988 -0.5136024</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.0028228434</internalNodes>
          <leafValues>0.05362766 -0.29618973</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.0014070631</internalNodes>
          <leafValues>-0.16668049 0.08809675</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.0006244071</internalNodes>
          <leafValues>-0.056006525 0.29278997</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.00063972734</internalNodes>
          <leafValues>0.22837752 -0.049139578</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0069023687</internalNodes>
          <leafValues>-0.59631056 0.024839751</leafValues></_>
        <_>
          <internalNodes>0 -1 566 4.0790037e-05</internalNodes>
          <leafValues>-0.1140314 0.105118476</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.006385072</internalNodes>
          <leafValues>-0.5037918 0.018109836</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.034449574</internalNodes>
          <leafValues>-0.056266066 0.18900333</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.004738949</internalNodes>
          <leafValues>0.12740235 -0.11615711</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.33647686</internalNodes>
          <leafValues>0.52880025 -0.021720773</leafValues></_>
        <_>
          <internalNodes>0 -1 781 4.062031e-05</internalNodes>
          <leafValues>-0.09677814 0.12745841</leafValues></_>
        <_>
          <internalNodes>0 -1 816 0.003978772</internalNodes>
          <leafValues>0.034900893 -0.31932434</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.0006234613</internalNodes>
          <leafValues>-0.03527788 0.31633428</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.0058660186</internalNodes>
          <leafValues>0.062542155 -0.17455193</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.19815387</internalNodes>
          <leafValues>-0.020594334 0.55938107</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.004525118</internalNodes>
          <leafValues>-0.7412173 0.016573446</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.006280778</internalNodes>
          <leafValues>-0.8873162 0.009445803</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0006715708</internalNodes>
          <leafValues>0.19420157 -0.054647103</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.0028170801</internalNodes>
          <leafValues>-0.35486317 0.03418223</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.0009034703</internalNodes>
          <leafValues>-0.060986318 0.16627261</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.0030297744</internalNodes>
          <leafValues>0.16616057 -0.06974022</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 0.010421221</internalNodes>
          <leafValues>0.025280027 -0.38103887</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.008692044</internalNodes>
          <leafValues>-0.066749245 0.16239202</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.0042809923</internalNodes>
          <leafValues>0.1668277 -0.066555165</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.010928624</internalNodes>
          <leafValues>0.02831811 -0.39912656</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.0006872005</internalNodes>
          <leafValues>0.07715842 -0.15012532</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.8828229</internalNodes>
          <leafValues>-0.59327215 0.013946448</leafValues></_>
        <_>
          <internalNodes>0 -1 966 0.0005370267</internalNodes>
          <leafValues>-0.04196675 0.23991778</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.0014961138</internalNodes>
          <leafValues>0.039542355 -0.27973917</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.001090992</internalNodes>
          <leafValues>-0.11821197 0.09982381</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.006326888</internalNodes>
          <leafValues>0.02605825 -0.39180893</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.0029652778</internalNodes>
          <leafValues>-0.2933989 0.0349981</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.01075498</internalNodes>
          <leafValues>0.035377048 -0.29178146</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.0006655288</internalNodes>
          <leafValues>0.24748011 -0.041327458</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.002958104</internalNodes>
          <leafValues>-0.14480354 0.07076639</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 -0.0021993928</internalNodes>
          <leafValues>-0.7383661 0.010767254</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.03172764</internalNodes>
          <leafValues>0.27932099 -0.03626858</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.025163652</internalNodes>
          <leafValues>0.04286527 -0.24906127</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.01883067</internalNodes>
          <leafValues>0.48780668 -0.021910172</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.0012352356</internalNodes>
          <leafValues>0.084572904 -0.13449617</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.09869784</internalNodes>
          <leafValues>-0.044285927 0.30831364</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.009513751</internalNodes>
          <leafValues>-0.018800376 0.5277767</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0031550676</internalNodes>
          <leafValues>0.021980328 -0.53499126</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.0015352026</internalNodes>
          <leafValues>0.016267512 -0.50687695</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.008938629</internalNodes>
          <leafValues>-0.03601392 0.31606966</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.08835505</internalNodes>
          <leafValues>0.02494083 -0.44618967</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.049516603</internalNodes>
          <leafValues>0.009809747 -0.90544033</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.00043632422</internalNodes>
          <leafValues>-0.043995462 0.23132856</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.006101232</internalNodes>
          <leafValues>-0.72016764 0.015894873</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0048653204</internalNodes>
          <leafValues>-0.45702875 0.018489562</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0070786932</internalNodes>
          <leafValues>0.11504693 -0.08891624</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.009807045</internalNodes>
          <leafValues>-0.05441439 0.23296049</leafValues></_>
        <_>
          <internalNodes>0 -1 987 1.2510548e-05</internalNodes>
          <leafValues>-0.08645954 0.119284</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0045467876</internalNodes>
          <leafValues>0.06539615 -0.15155281</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.020259514</internalNodes>
          <leafValues>-0.907689 0.0073574167</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0035430354</internalNodes>
          <leafValues>-0.10217548 0.09223567</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.008666161</internalNodes>
          <leafValues>-0.057213698 0.21438478</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.00015501666</internalNodes>
          <leafValues>0.074689984 -0.14737153</leafValues></_>
        <_>
          <internalNodes>0 -1 727 4.354264e-05</internalNodes>
          <leafValues>-0.05265765 0.219645</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.005083716</internalNodes>
          <leafValues>0.021603622 -0.50439286</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 3.999933e-05</internalNodes>
          <leafValues>-0.09261877 0.10619822</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.10095216</internalNodes>
          <leafValues>0.0138242645 -0.7153841</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.07622914</internalNodes>
          <leafValues>-0.024736833 0.41433054</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.0019812202</internalNodes>
          <leafValues>0.07622415 -0.15121688</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.03205227</internalNodes>
          <leafValues>-0.04379098 0.24948016</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.0030111477</internalNodes>
          <leafValues>-0.42414197 0.024958204</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.00047612644</internalNodes>
          <leafValues>-0.050081994 0.19554469</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.0005688085</internalNodes>
          <leafValues>-0.0322619 0.28604007</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.018651064</internalNodes>
          <leafValues>-0.27121237 0.040981833</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0029340452</internalNodes>
          <leafValues>-0.47479635 0.020283613</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 0.0018009103</internalNodes>
          <leafValues>0.010549144 -0.7445808</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.03173581</internalNodes>
          <leafValues>0.23449278 -0.040390756</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0032115402</internalNodes>
          <leafValues>-0.183401 0.06361073</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.005632884</internalNodes>
          <leafValues>-0.1949275 0.052770033</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.40712318</internalNodes>
          <leafValues>0.64539844 -0.018313339</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -3.7700804e-05</internalNodes>
          <leafValues>0.09074809 -0.10174879</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.003854096</internalNodes>
          <leafValues>0.024333864 -0.39889026</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.0027347063</internalNodes>
          <leafValues>-0.48717448 0.016383624</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.00032247422</internalNodes>
          <leafValues>0.18240869 -0.052977968</leafValues></_>
        <_>
          <internalNodes>0 -1 494 3.4033386e-05</internalNodes>
          <leafValues>-0.081183285 0.11430079</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.07834443</internalNodes>
          <leafValues>-0.15324154 0.06396135</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00043761684</internalNodes>
          <leafValues>0.066096954 -0.1602827</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.040293947</internalNodes>
          <leafValues>-0.021866571 0.5491272</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.0007519046</internalNodes>
          <leafValues>0.23489615 -0.042810317</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.00315269</internalNodes>
          <leafValues>-0.18270004 0.0589501</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.005221871</internalNodes>
          <leafValues>0.010304951 -0.7931641</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.001936288</internalNodes>
          <leafValues>0.01476894 -0.54729134</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2102351</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 489 -0.03303141</internalNodes>
          <leafValues>0.21973094 -0.16907895</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.004626394</internalNodes>
          <leafValues>0.12771447 -0.30554095</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.050165534</internalNodes>
          <leafValues>-0.14367099 0.16925932</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.0031209448</internalNodes>
          <leafValues>0.25925744 -0.087953545</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.0013894166</internalNodes>
          <leafValues>0.05179262 -0.26624024</leafValues></_>
        <_>
          <internalNodes>0 -1 437 3.6765094e-05</internalNodes>
          <leafValues>-0.13178585 0.14185911</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.013694674</internalNodes>
          <leafValues>0.051940195 -0.28864747</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.022828568</internalNodes>
          <leafValues>-0.13566749 0.123641975</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.02890201</internalNodes>
          <leafValues>-0.07919965 0.25270346</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.06871213</internalNodes>
          <leafValues>0.3364286 -0.04142775</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0020256238</internalNodes>
          <leafValues>0.04956709 -0.27237722</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.000679984</internalNodes>
          <leafValues>0.28869206 -0.04040961</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.0016545535</internalNodes>
          <leafValues>-0.10095392 0.1166042</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.002159101</internalNodes>
          <leafValues>0.0830956 -0.17608622</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.0081378715</internalNodes>
          <leafValues>-0.07014578 0.18040875</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.005836583</internalNodes>
          <leafValues>-0.2362704 0.050793417</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 3.28857e-05</internalNodes>
          <leafValues>-0.08307601 0.14988574</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.0003013977</internalNodes>
          <leafValues>0.06856327 -0.15796848</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.011980031</internalNodes>
          <leafValues>-0.0715108 0.15201841</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.08136174</internalNodes>
          <leafValues>0.020279644 -0.6529444</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.0005445911</internalNodes>
          <leafValues>0.28493813 -0.04038877</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0046768915</internalNodes>
          <leafValues>-0.51671505 0.022517925</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.011280071</internalNodes>
          <leafValues>0.057388995 -0.1810716</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.0068274527</internalNodes>
          <leafValues>-0.25752762 0.045767233</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.07253946</internalNodes>
          <leafValues>0.45873794 -0.029447202</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.0022363341</internalNodes>
          <leafValues>-0.1331973 0.110174276</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.10363746</internalNodes>
          <leafValues>0.2828004 -0.046402838</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.0063357893</internalNodes>
          <leafValues>-0.09052285 0.13938156</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.01453176</internalNodes>
          <leafValues>0.051595144 -0.26224855</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.1454896</internalNodes>
          <leafValues>-0.025547618 0.42058724</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 -0.00018466025</internalNodes>
          <leafValues>-0.13431887 0.08154698</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.00020683213</internalNodes>
          <leafValues>-0.061212864 0.17098999</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.017757945</internalNodes>
          <leafValues>-0.6545369 0.018546777</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0053881668</internalNodes>
          <leafValues>-0.0310947 0.3654621</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.0014086375</internalNodes>
          <leafValues>0.07300261 -0.14398207</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.015181785</internalNodes>
          <leafValues>-0.06550675 0.15342608</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.025754783</internalNodes>
          <leafValues>0.057902284 -0.23442537</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.0027593179</internalNodes>
          <leafValues>0.02967658 -0.3580168</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.014155036</internalNodes>
          <leafValues>0.018236421 -0.5076848</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.049046278</internalNodes>
          <leafValues>-0.32359606 0.030165276</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0006588233</internalNodes>
          <leafValues>-0.035725772 0.31010622</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.016541148</internalNodes>
          <leafValues>-0.026621656 0.3636679</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 0.0040158997</internalNodes>
          <leafValues>0.03125714 -0.28883493</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 3.10276e-05</internalNodes>
          <leafValues>-0.094110504 0.09767205</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0026464523</internalNodes>
          <leafValues>-0.71234816 0.013295644</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.00025645195</internalNodes>
          <leafValues>0.16768001 -0.053227592</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 -0.0021230634</internalNodes>
          <leafValues>-0.26652464 0.035953443</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0014209158</internalNodes>
          <leafValues>0.13169675 -0.06816457</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.00086864474</internalNodes>
          <leafValues>0.05718037 -0.16662307</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.02534043</internalNodes>
          <leafValues>-0.24105781 0.047371846</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.006392833</internalNodes>
          <leafValues>-0.4064503 0.02068617</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.017374886</internalNodes>
          <leafValues>0.27896947 -0.035438444</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.0050361548</internalNodes>
          <leafValues>-0.29471865 0.036427233</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.002021775</internalNodes>
          <leafValues>-0.28224546 0.031041069</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.011791429</internalNodes>
          <leafValues>0.16697997 -0.06672966</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.10935627</internalNodes>
          <leafValues>-0.48966646 0.0206564</leafValues></_>
        <_>
          <internalNodes>0 -1 749 0.0004802735</internalNodes>
          <leafValues>-0.03893609 0.24149144</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.005553988</internalNodes>
          <leafValues>0.01555898 -0.6670101</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -3.3424585e-05</internalNodes>
          <leafValues>0.04634562 -0.1987221</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.0004109351</internalNodes>
          <leafValues>0.2112333 -0.049578972</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 0.07295257</internalNodes>
          <leafValues>-0.019642986 0.4369628</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.011365659</internalNodes>
          <leafValues>-0.045470923 0.200542</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 0.004438446</internalNodes>
          <leafValues>0.06237683 -0.17218052</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.006407053</internalNodes>
          <leafValues>0.1159366 -0.091186516</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 0.008361493</internalNodes>
          <leafValues>-0.051413007 0.20764722</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.0014494844</internalNodes>
          <leafValues>0.099306405 -0.10797286</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.004577243</internalNodes>
          <leafValues>-0.2583222 0.048665732</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.46612775</internalNodes>
          <leafValues>0.8048857 -0.013417566</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0027754153</internalNodes>
          <leafValues>0.09283123 -0.113227576</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.056904413</internalNodes>
          <leafValues>0.15366969 -0.069290675</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.0019032861</internalNodes>
          <leafValues>-0.25254536 0.046581816</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.010379022</internalNodes>
          <leafValues>-0.062045515 0.14895493</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.00028778927</internalNodes>
          <leafValues>-0.13012479 0.07719801</leafValues></_>
        <_>
          <internalNodes>0 -1 104 5.7465302e-05</internalNodes>
          <leafValues>-0.08415768 0.13208257</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.00041233393</internalNodes>
          <leafValues>-0.04186914 0.23452047</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 4.7834154e-05</internalNodes>
          <leafValues>-0.10113011 0.095744945</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -0.016553</internalNodes>
          <leafValues>-0.567208 0.019405937</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.0073071076</internalNodes>
          <leafValues>-0.68438977 0.012126251</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.005468744</internalNodes>
          <leafValues>0.24997218 -0.043909892</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.01612935</internalNodes>
          <leafValues>-0.04826455 0.24314688</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.009748225</internalNodes>
          <leafValues>-0.42445198 0.023699671</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -3.6748075e-05</internalNodes>
          <leafValues>0.09755885 -0.09855171</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.0024240476</internalNodes>
          <leafValues>-0.46429858 0.019534556</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.010259064</internalNodes>
          <leafValues>0.22009061 -0.04009208</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0044265892</internalNodes>
          <leafValues>0.14351186 -0.080349386</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 0.0007823695</internalNodes>
          <leafValues>-0.07922083 0.12832935</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.011890693</internalNodes>
          <leafValues>0.014393752 -0.61065805</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 0.00070541655</internalNodes>
          <leafValues>-0.03347725 0.27619</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.0023596324</internalNodes>
          <leafValues>0.02248869 -0.46686077</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.013023203</internalNodes>
          <leafValues>-0.040768802 0.24875227</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.00011529436</internalNodes>
          <leafValues>0.077813245 -0.13634071</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.0017547426</internalNodes>
          <leafValues>-0.13556074 0.067293815</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -3.320796e-05</internalNodes>
          <leafValues>0.10655208 -0.0848865</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.00020055278</internalNodes>
          <leafValues>0.20028101 -0.04691632</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.00078008283</internalNodes>
          <leafValues>-0.15004133 0.06789132</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.008547467</internalNodes>
          <leafValues>0.011938698 -0.64170146</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.0003852506</internalNodes>
          <leafValues>0.21017659 -0.043482956</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.00045351317</internalNodes>
          <leafValues>-0.12185862 0.07390525</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0018275563</internalNodes>
          <leafValues>-0.7487762 0.013264098</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -3.5991296e-05</internalNodes>
          <leafValues>0.117382646 -0.07634078</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects><_>0 0 1 8 -1.</_><_>0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 22 -1.</_><_>0 11 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 24 -1.</_><_>0 12 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 2 -1.</_><_>2 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 4 -1.</_><_>0 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 3 -1.</_><_>2 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 6 -1.</_><_>0 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 13 -1.</_><_>2 0 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 1 -1.</_><_>3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 4 -1.</_><_>0 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 4 -1.</_><_>3 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 1 -1.</_><_>4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 10 1 -1.</_><_>5 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 1 -1.</_><_>6 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>8 0 8 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 2 -1.</_><_>10 0 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 20 -1.</_><_>0 0 10 10 2.</_><_>10 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 22 -1.</_><_>0 0 10 11 2.</_><_>10 11 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 1 -1.</_><_>11 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 1 -1.</_><_>12 0 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 2 -1.</_><_>12 0 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 24 -1.</_><_>0 12 12 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>0 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 5 -1.</_><_>2 1 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 9 16 -1.</_><_>3 1 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 16 14 -1.</_><_>0 1 8 7 2.</_><_>8 8 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 16 -1.</_><_>8 1 8 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 2 -1.</_><_>1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 1 22 -1.</_><_>0 13 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 16 -1.</_><_>2 2 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 9 16 -1.</_><_>3 2 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 9 17 -1.</_><_>3 2 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 10 -1.</_><_>8 2 8 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 16 -1.</_><_>8 2 8 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 22 22 -1.</_><_>0 13 22 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 14 -1.</_><_>0 9 24 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 22 -1.</_><_>0 13 24 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 4 4 -1.</_><_>2 3 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 6 12 -1.</_><_>2 3 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 9 12 -1.</_><_>3 3 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 20 -1.</_><_>0 3 6 10 2.</_><_>6 13 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 12 -1.</_><_>8 3 8 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 3 4 -1.</_><_>1 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 6 -1.</_><_>1 4 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 12 -1.</_><_>2 4 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 9 10 -1.</_><_>3 4 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 8 20 -1.</_><_>0 4 4 10 2.</_><_>4 14 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 12 13 -1.</_><_>4 4 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 22 16 -1.</_><_>11 4 11 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 21 6 -1.</_><_>0 6 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 1 8 -1.</_><_>0 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 5 -1.</_><_>1 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 6 -1.</_><_>1 5 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 1 12 -1.</_><_>0 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 12 -1.</_><_>1 5 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 12 -1.</_><_>2 5 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 14 -1.</_><_>2 5 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 18 -1.</_><_>0 5 3 9 2.</_><_>3 14 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 9 16 -1.</_><_>3 5 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 17 -1.</_><_>4 5 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 10 6 -1.</_><_>0 5 5 3 2.</_><_>5 8 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 16 -1.</_><_>1 6 1 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 10 -1.</_><_>2 6 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 12 -1.</_><_>2 6 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 10 -1.</_><_>3 6 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 10 16 -1.</_><_>0 6 5 8 2.</_><_>5 14 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 12 10 -1.</_><_>0 6 6 5 2.</_><_>6 11 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 18 6 -1.</_><_>0 6 9 3 2.</_><_>9 9 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 24 2 -1.</_><_>0 6 12 1 2.</_><_>12 7 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 6 10 -1.</_><_>2 7 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 6 14 -1.</_><_>2 7 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 9 9 -1.</_><_>3 7 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 9 -1.</_><_>2 8 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 12 16 -1.</_><_>4 8 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 14 6 -1.</_><_>0 8 7 3 2.</_><_>7 11 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 3 1 -1.</_><_>1 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 6 12 -1.</_><_>0 9 3 6 2.</_><_>3 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 6 15 -1.</_><_>3 9 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 8 3 -1.</_><_>4 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 5 6 -1.</_><_>0 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 6 4 -1.</_><_>0 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 10 8 -1.</_><_>0 13 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 6 4 -1.</_><_>0 10 3 2 2.</_><_>3 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 24 8 -1.</_><_>8 10 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 2 2 -1.</_><_>0 11 1 1 2.</_><_>1 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 1 12 -1.</_><_>0 17 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 4 6 -1.</_><_>0 11 2 3 2.</_><_>2 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 9 13 -1.</_><_>3 11 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 13 6 -1.</_><_>0 14 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 2 8 -1.</_><_>0 12 1 4 2.</_><_>1 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 8 10 -1.</_><_>0 12 4 5 2.</_><_>4 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 12 11 -1.</_><_>4 12 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 12 -1.</_><_>8 12 8 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 3 -1.</_><_>12 12 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 3 2 -1.</_><_>1 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 2 6 -1.</_><_>0 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 9 7 -1.</_><_>3 13 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 8 10 -1.</_><_>0 13 4 5 2.</_><_>4 18 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 6 4 -1.</_><_>0 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 10 4 -1.</_><_>0 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 20 6 -1.</_><_>10 13 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 22 2 -1.</_><_>0 14 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 10 -1.</_><_>1 14 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 12 10 -1.</_><_>4 14 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 1 2 -1.</_><_>0 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 12 5 -1.</_><_>4 15 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 10 5 -1.</_><_>5 15 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 19 6 -1.</_><_>0 17 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 18 4 -1.</_><_>9 16 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 6 -1.</_><_>0 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 3 6 -1.</_><_>0 20 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 12 6 -1.</_><_>0 21 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 1 -1.</_><_>1 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 1 4 -1.</_><_>0 21 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 6 4 -1.</_><_>0 21 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 2 4 -1.</_><_>0 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 2 1 -1.</_><_>1 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 24 3 -1.</_><_>0 22 24 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 2 1 -1.</_><_>1 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 1 -1.</_><_>3 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 2 -1.</_><_>0 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 10 2 -1.</_><_>0 23 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 21 2 -1.</_><_>0 23 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 24 2 -1.</_><_>0 23 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 4 1 -1.</_><_>2 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 6 1 -1.</_><_>3 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 22 1 -1.</_><_>11 23 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 24 1 -1.</_><_>12 23 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 1 2 -1.</_><_>1 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 4 2 -1.</_><_>3 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 9 1 -1.</_><_>4 0 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 9 2 -1.</_><_>4 0 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 18 18 -1.</_><_>7 0 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 7 3 -1.</_><_>1 1 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 13 9 -1.</_><_>1 3 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 13 12 -1.</_><_>1 4 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 3 7 -1.</_><_>2 1 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 8 6 -1.</_><_>1 1 4 3 2.</_><_>5 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 8 14 -1.</_><_>1 1 4 7 2.</_><_>5 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 12 4 -1.</_><_>1 1 6 2 2.</_><_>7 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 2 1 -1.</_><_>2 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 6 6 -1.</_><_>1 2 3 3 2.</_><_>4 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 8 12 -1.</_><_>1 2 4 6 2.</_><_>5 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 10 4 -1.</_><_>1 2 5 2 2.</_><_>6 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 21 9 -1.</_><_>8 2 7 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 23 9 -1.</_><_>1 5 23 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 2 6 -1.</_><_>1 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 21 4 -1.</_><_>1 5 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 12 5 -1.</_><_>7 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 14 10 -1.</_><_>1 5 7 5 2.</_><_>8 10 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 18 10 -1.</_><_>10 6 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 20 4 -1.</_><_>11 6 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 3 1 -1.</_><_>2 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 3 6 -1.</_><_>2 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 3 1 -1.</_><_>2 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 3 1 -1.</_><_>2 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 1 12 -1.</_><_>1 15 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 6 11 -1.</_><_>4 9 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 6 12 -1.</_><_>4 9 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 12 6 -1.</_><_>5 9 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 10 11 -1.</_><_>6 9 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 6 8 -1.</_><_>1 13 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 7 6 -1.</_><_>1 12 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 22 2 -1.</_><_>1 9 11 1 2.</_><_>12 10 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 3 7 -1.</_><_>2 10 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 8 6 -1.</_><_>1 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 2 2 -1.</_><_>1 11 1 1 2.</_><_>2 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 6 5 -1.</_><_>4 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 6 10 -1.</_><_>1 11 3 5 2.</_><_>4 16 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 9 4 -1.</_><_>1 13 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 21 12 -1.</_><_>1 17 21 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 3 5 -1.</_><_>2 12 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 3 11 -1.</_><_>2 12 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 4 4 -1.</_><_>1 12 2 2 2.</_><_>3 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 2 4 -1.</_><_>1 13 1 2 2.</_><_>2 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 9 7 -1.</_><_>4 13 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 15 1 -1.</_><_>6 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 12 6 -1.</_><_>1 13 6 3 2.</_><_>7 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 18 8 -1.</_><_>7 13 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 18 9 -1.</_><_>7 13 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 2 2 -1.</_><_>1 14 1 1 2.</_><_>2 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 3 7 -1.</_><_>2 14 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 6 1 -1.</_><_>4 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 12 3 -1.</_><_>5 14 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 12 7 -1.</_><_>5 14 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 8 9 -1.</_><_>5 14 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 8 7 -1.</_><_>5 15 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 2 8 -1.</_><_>1 20 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 8 8 -1.</_><_>1 16 4 4 2.</_><_>5 20 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 2 2 -1.</_><_>1 20 1 1 2.</_><_>2 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 7 4 -1.</_><_>1 22 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 23 3 -1.</_><_>1 21 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 3 3 -1.</_><_>2 21 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 12 2 -1.</_><_>1 22 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 12 3 -1.</_><_>1 22 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 6 1 -1.</_><_>3 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 6 2 -1.</_><_>3 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 3 2 -1.</_><_>1 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 4 2 -1.</_><_>1 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 23 4 1 -1.</_><_>3 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 2 -1.</_><_>4 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 6 2 -1.</_><_>5 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 6 8 -1.</_><_>2 0 3 4 2.</_><_>5 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 6 24 -1.</_><_>2 0 3 12 2.</_><_>5 12 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 16 -1.</_><_>2 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 16 1 -1.</_><_>10 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 18 8 -1.</_><_>2 0 9 4 2.</_><_>11 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 10 12 -1.</_><_>2 4 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 20 23 -1.</_><_>12 0 10 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 19 15 -1.</_><_>2 5 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 6 14 -1.</_><_>2 1 3 7 2.</_><_>5 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 6 16 -1.</_><_>2 1 3 8 2.</_><_>5 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 22 8 -1.</_><_>2 1 11 4 2.</_><_>13 5 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 21 16 -1.</_><_>9 2 7 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 20 14 -1.</_><_>12 2 10 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 20 19 -1.</_><_>12 2 10 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 2 18 -1.</_><_>2 9 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 2 2 -1.</_><_>2 4 1 1 2.</_><_>3 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 3 9 -1.</_><_>3 4 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 10 6 -1.</_><_>7 4 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 19 9 -1.</_><_>2 7 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 3 4 -1.</_><_>3 5 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 8 8 -1.</_><_>2 5 4 4 2.</_><_>6 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 8 5 -1.</_><_>6 5 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 20 18 -1.</_><_>2 11 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 14 6 -1.</_><_>2 6 7 3 2.</_><_>9 9 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 1 2 -1.</_><_>2 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 1 15 -1.</_><_>2 12 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 22 15 -1.</_><_>2 12 22 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 2 12 -1.</_><_>2 8 1 6 2.</_><_>3 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 15 12 -1.</_><_>7 8 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 9 6 -1.</_><_>2 10 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 6 5 -1.</_><_>5 9 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 9 7 -1.</_><_>5 9 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 8 4 -1.</_><_>2 11 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 2 6 -1.</_><_>2 10 1 3 2.</_><_>3 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 3 4 -1.</_><_>2 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 16 2 -1.</_><_>2 10 8 1 2.</_><_>10 11 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 1 2 -1.</_><_>2 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 3 4 -1.</_><_>2 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 21 8 -1.</_><_>2 15 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 3 12 -1.</_><_>2 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 21 3 -1.</_><_>9 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 20 8 -1.</_><_>2 12 10 4 2.</_><_>12 16 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 21 10 -1.</_><_>2 17 21 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 3 10 -1.</_><_>3 14 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 8 2 -1.</_><_>2 14 4 1 2.</_><_>6 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 21 1 -1.</_><_>9 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 5 9 -1.</_><_>2 18 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 18 3 -1.</_><_>8 15 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 2 2 -1.</_><_>2 17 1 1 2.</_><_>3 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 22 4 -1.</_><_>13 17 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 6 2 -1.</_><_>2 18 3 1 2.</_><_>5 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 10 6 -1.</_><_>2 18 5 3 2.</_><_>7 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 20 6 -1.</_><_>2 20 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 19 2 2 -1.</_><_>2 19 1 1 2.</_><_>3 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 1 4 -1.</_><_>2 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 3 2 -1.</_><_>3 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 3 4 -1.</_><_>3 20 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 20 2 -1.</_><_>2 21 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 21 21 2 -1.</_><_>9 21 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 2 1 -1.</_><_>3 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 20 2 -1.</_><_>2 23 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 1 18 -1.</_><_>3 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 6 14 -1.</_><_>6 0 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 8 16 -1.</_><_>3 0 4 8 2.</_><_>7 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 12 4 -1.</_><_>3 0 6 2 2.</_><_>9 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 1 -1.</_><_>12 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 14 2 -1.</_><_>3 1 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 14 6 -1.</_><_>3 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 15 4 -1.</_><_>3 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 15 9 -1.</_><_>3 3 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 17 12 -1.</_><_>3 4 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 4 -1.</_><_>3 2 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 6 -1.</_><_>3 2 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 1 18 -1.</_><_>3 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 18 18 -1.</_><_>3 7 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 20 15 -1.</_><_>3 6 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 18 5 -1.</_><_>9 2 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 18 18 -1.</_><_>9 2 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 18 20 -1.</_><_>12 2 9 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 2 2 -1.</_><_>3 3 1 1 2.</_><_>4 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 3 10 -1.</_><_>4 3 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 6 6 -1.</_><_>3 5 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 18 16 -1.</_><_>12 3 9 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 19 16 -1.</_><_>3 11 19 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 3 4 -1.</_><_>3 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 19 3 -1.</_><_>3 5 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 14 16 -1.</_><_>10 6 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 20 7 -1.</_><_>13 6 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 20 18 -1.</_><_>3 15 20 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 2 2 -1.</_><_>3 7 1 1 2.</_><_>4 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 21 16 -1.</_><_>10 7 7 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 21 17 -1.</_><_>10 7 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 8 15 -1.</_><_>3 13 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 9 6 -1.</_><_>3 10 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 20 2 -1.</_><_>3 8 10 1 2.</_><_>13 9 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 14 3 -1.</_><_>3 9 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 2 4 -1.</_><_>3 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 3 4 -1.</_><_>3 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 18 3 -1.</_><_>3 10 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 1 4 -1.</_><_>3 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 5 4 -1.</_><_>3 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 3 10 -1.</_><_>4 11 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 10 6 -1.</_><_>3 11 5 3 2.</_><_>8 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 12 4 -1.</_><_>3 13 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 6 8 -1.</_><_>5 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 4 6 -1.</_><_>3 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 8 6 -1.</_><_>3 12 4 3 2.</_><_>7 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 19 3 -1.</_><_>3 13 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 18 6 -1.</_><_>9 13 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 3 1 -1.</_><_>4 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 3 4 -1.</_><_>4 14 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 15 5 -1.</_><_>8 14 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 18 4 -1.</_><_>9 14 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 18 4 -1.</_><_>9 15 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 14 5 -1.</_><_>10 15 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 12 2 -1.</_><_>7 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 18 3 -1.</_><_>9 16 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 18 8 -1.</_><_>3 20 18 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 18 2 -1.</_><_>9 17 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 20 2 -1.</_><_>13 17 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 21 3 -1.</_><_>3 18 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 2 4 -1.</_><_>3 18 1 2 2.</_><_>4 20 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 7 3 -1.</_><_>3 20 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 17 4 -1.</_><_>3 21 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 1 4 -1.</_><_>3 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 22 15 2 -1.</_><_>3 23 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 23 2 1 -1.</_><_>4 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 6 24 -1.</_><_>4 0 3 12 2.</_><_>7 12 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 6 13 -1.</_><_>7 0 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 8 2 -1.</_><_>4 0 4 1 2.</_><_>8 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 1 -1.</_><_>11 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 8 6 -1.</_><_>4 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 24 -1.</_><_>4 12 14 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 15 2 -1.</_><_>4 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 4 14 -1.</_><_>6 1 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 18 23 -1.</_><_>13 1 9 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 16 12 -1.</_><_>4 5 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 17 2 -1.</_><_>4 2 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 10 4 -1.</_><_>4 2 5 2 2.</_><_>9 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 10 6 -1.</_><_>4 2 5 3 2.</_><_>9 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 9 12 -1.</_><_>4 6 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 3 9 -1.</_><_>5 5 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 12 7 -1.</_><_>10 5 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 18 18 -1.</_><_>4 14 18 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 2 2 -1.</_><_>4 6 1 1 2.</_><_>5 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 4 3 -1.</_><_>4 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 10 1 -1.</_><_>9 6 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 12 15 -1.</_><_>10 6 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 16 18 -1.</_><_>4 12 16 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 7 15 14 -1.</_><_>4 14 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 2 10 -1.</_><_>4 8 1 5 2.</_><_>5 13 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 3 7 -1.</_><_>5 8 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 1 6 -1.</_><_>4 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 3 2 -1.</_><_>4 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 4 6 -1.</_><_>4 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 3 4 -1.</_><_>5 10 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 3 8 -1.</_><_>5 11 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 12 9 -1.</_><_>8 13 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 7 4 -1.</_><_>4 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 1 6 -1.</_><_>4 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 6 9 -1.</_><_>6 14 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 12 4 -1.</_><_>4 14 6 2 2.</_><_>10 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 16 6 -1.</_><_>4 14 8 3 2.</_><_>12 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 3 2 -1.</_><_>4 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 15 4 -1.</_><_>4 17 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 18 6 -1.</_><_>4 17 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 6 6 -1.</_><_>6 16 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 15 4 -1.</_><_>9 17 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 15 2 -1.</_><_>9 18 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 20 6 -1.</_><_>14 18 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 19 6 -1.</_><_>4 20 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 19 18 2 -1.</_><_>10 19 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 6 2 -1.</_><_>6 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 3 2 -1.</_><_>4 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 23 18 1 -1.</_><_>13 23 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 4 13 -1.</_><_>7 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 4 17 -1.</_><_>7 0 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 6 -1.</_><_>5 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 18 24 -1.</_><_>5 8 18 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 18 12 -1.</_><_>11 1 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 14 20 -1.</_><_>5 1 7 10 2.</_><_>12 11 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 18 23 -1.</_><_>14 1 9 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 12 15 -1.</_><_>5 6 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 3 18 -1.</_><_>6 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 15 5 -1.</_><_>10 2 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 8 12 -1.</_><_>5 6 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 11 12 -1.</_><_>5 6 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 6 3 -1.</_><_>7 3 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 18 21 -1.</_><_>14 3 9 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 13 12 -1.</_><_>5 7 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 2 2 -1.</_><_>5 4 1 1 2.</_><_>6 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 2 20 -1.</_><_>5 14 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 16 14 -1.</_><_>5 11 16 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 15 18 -1.</_><_>5 14 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 2 2 -1.</_><_>5 6 1 1 2.</_><_>6 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 14 2 -1.</_><_>5 6 7 1 2.</_><_>12 7 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 10 6 -1.</_><_>5 9 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 7 14 16 -1.</_><_>5 15 14 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 4 6 -1.</_><_>5 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 10 13 -1.</_><_>10 9 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 12 4 -1.</_><_>5 11 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 1 9 -1.</_><_>5 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 2 4 -1.</_><_>5 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 10 6 -1.</_><_>5 13 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 2 2 -1.</_><_>5 11 1 1 2.</_><_>6 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 1 4 -1.</_><_>5 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 2 6 -1.</_><_>5 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 10 3 -1.</_><_>5 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 2 4 -1.</_><_>6 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 3 5 -1.</_><_>6 12 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 2 4 -1.</_><_>5 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 2 6 -1.</_><_>5 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 12 1 -1.</_><_>9 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 3 4 -1.</_><_>5 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 4 4 -1.</_><_>5 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 8 4 -1.</_><_>5 13 4 2 2.</_><_>9 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 1 2 -1.</_><_>5 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 3 8 -1.</_><_>5 18 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 12 4 -1.</_><_>5 14 6 2 2.</_><_>11 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 14 4 -1.</_><_>5 14 7 2 2.</_><_>12 16 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 6 5 -1.</_><_>7 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 16 2 -1.</_><_>5 15 8 1 2.</_><_>13 16 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 15 3 -1.</_><_>5 16 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 16 4 -1.</_><_>5 17 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 17 9 -1.</_><_>5 18 17 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 12 5 -1.</_><_>9 16 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 12 6 -1.</_><_>9 16 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 16 3 -1.</_><_>13 16 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 16 4 -1.</_><_>13 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 18 7 -1.</_><_>11 17 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 16 6 -1.</_><_>5 19 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 15 3 -1.</_><_>5 19 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 2 2 -1.</_><_>5 19 1 1 2.</_><_>6 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 2 2 -1.</_><_>5 20 1 1 2.</_><_>6 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 21 6 2 -1.</_><_>5 22 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 2 2 -1.</_><_>5 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 6 2 -1.</_><_>5 22 3 1 2.</_><_>8 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 2 4 -1.</_><_>6 0 1 2 2.</_><_>7 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 4 7 -1.</_><_>8 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 6 15 -1.</_><_>8 0 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 9 7 -1.</_><_>9 0 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 6 12 -1.</_><_>9 0 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 11 2 -1.</_><_>6 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 11 12 -1.</_><_>6 4 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 6 -1.</_><_>6 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 6 -1.</_><_>6 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 15 15 -1.</_><_>6 5 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 15 24 -1.</_><_>6 8 15 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 4 12 -1.</_><_>8 1 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 9 5 -1.</_><_>9 1 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 12 6 -1.</_><_>6 3 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 13 22 -1.</_><_>6 12 13 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 4 9 -1.</_><_>8 2 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 6 12 -1.</_><_>6 2 3 6 2.</_><_>9 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 10 12 -1.</_><_>6 6 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 10 2 -1.</_><_>6 3 5 1 2.</_><_>11 4 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 16 10 -1.</_><_>6 3 8 5 2.</_><_>14 8 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 6 5 -1.</_><_>9 4 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 16 8 -1.</_><_>6 4 8 4 2.</_><_>14 8 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 1 6 -1.</_><_>6 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 2 12 -1.</_><_>7 5 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 13 8 -1.</_><_>6 9 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 2 3 -1.</_><_>6 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 14 3 -1.</_><_>13 7 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 16 14 -1.</_><_>14 7 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 2 6 -1.</_><_>6 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 7 6 -1.</_><_>6 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 18 16 -1.</_><_>6 8 9 8 2.</_><_>15 16 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 11 4 -1.</_><_>6 10 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 1 12 -1.</_><_>6 13 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 13 15 -1.</_><_>6 14 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 6 4 -1.</_><_>6 12 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 12 4 -1.</_><_>6 12 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 14 4 -1.</_><_>6 12 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 8 4 -1.</_><_>6 11 4 2 2.</_><_>10 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 12 4 -1.</_><_>10 11 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 2 6 -1.</_><_>6 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 4 4 -1.</_><_>6 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 12 3 -1.</_><_>10 12 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 6 4 -1.</_><_>6 13 3 2 2.</_><_>9 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 12 4 -1.</_><_>6 14 6 2 2.</_><_>12 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 11 6 -1.</_><_>6 18 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 15 9 -1.</_><_>6 18 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 6 1 -1.</_><_>8 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 6 4 -1.</_><_>8 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 4 4 -1.</_><_>6 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 12 5 -1.</_><_>10 16 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 12 6 -1.</_><_>6 19 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 17 8 4 -1.</_><_>10 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 11 6 -1.</_><_>6 20 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 6 1 -1.</_><_>8 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 13 4 -1.</_><_>6 21 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 1 2 -1.</_><_>6 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 8 2 -1.</_><_>6 21 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 13 4 -1.</_><_>6 22 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 23 12 1 -1.</_><_>12 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 4 8 -1.</_><_>9 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 8 -1.</_><_>7 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 15 -1.</_><_>7 5 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 4 14 -1.</_><_>9 1 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 3 15 -1.</_><_>7 6 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 12 6 -1.</_><_>11 1 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 6 12 -1.</_><_>7 5 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 7 12 -1.</_><_>7 5 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 8 -1.</_><_>7 5 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 18 -1.</_><_>7 10 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 11 6 -1.</_><_>7 5 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 3 6 5 -1.</_><_>10 3 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 3 4 6 -1.</_><_>7 5 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 3 7 4 -1.</_><_>7 5 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 6 3 -1.</_><_>10 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 14 6 -1.</_><_>7 5 7 3 2.</_><_>14 8 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 2 3 -1.</_><_>7 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 3 6 -1.</_><_>7 8 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 10 4 -1.</_><_>7 6 5 2 2.</_><_>12 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 11 18 -1.</_><_>7 12 11 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 14 18 -1.</_><_>7 12 14 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 9 8 -1.</_><_>7 11 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 10 16 -1.</_><_>7 15 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 2 2 -1.</_><_>8 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 2 4 -1.</_><_>7 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 3 3 -1.</_><_>7 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 4 4 -1.</_><_>7 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 4 9 -1.</_><_>7 11 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 9 4 -1.</_><_>7 10 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 9 14 -1.</_><_>7 15 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 10 6 -1.</_><_>7 11 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 14 3 -1.</_><_>7 9 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 2 6 -1.</_><_>7 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 8 4 -1.</_><_>7 11 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 3 6 -1.</_><_>7 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 6 4 -1.</_><_>7 10 3 2 2.</_><_>10 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 9 9 -1.</_><_>10 10 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 8 2 -1.</_><_>7 10 4 1 2.</_><_>11 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 10 3 -1.</_><_>7 11 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 6 3 -1.</_><_>9 11 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 9 9 -1.</_><_>10 11 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 4 4 -1.</_><_>7 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 5 6 -1.</_><_>7 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 10 12 -1.</_><_>7 11 5 6 2.</_><_>12 17 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 9 2 -1.</_><_>10 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 4 4 -1.</_><_>7 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 2 2 -1.</_><_>7 13 1 1 2.</_><_>8 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 1 4 -1.</_><_>7 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 3 4 -1.</_><_>7 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 12 6 -1.</_><_>7 15 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 2 6 -1.</_><_>7 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 13 3 -1.</_><_>7 15 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 4 6 -1.</_><_>7 18 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 5 4 -1.</_><_>7 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 12 9 -1.</_><_>7 18 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 2 2 -1.</_><_>7 16 1 1 2.</_><_>8 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 7 6 -1.</_><_>7 18 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 10 4 -1.</_><_>7 18 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 6 2 -1.</_><_>9 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 6 4 -1.</_><_>7 19 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 10 4 -1.</_><_>7 19 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 12 6 -1.</_><_>7 20 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 6 4 -1.</_><_>7 20 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 17 6 -1.</_><_>7 20 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 19 2 2 -1.</_><_>7 19 1 1 2.</_><_>8 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 19 6 2 -1.</_><_>9 19 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 2 2 -1.</_><_>7 20 1 1 2.</_><_>8 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 2 2 -1.</_><_>7 21 1 1 2.</_><_>8 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 1 2 -1.</_><_>7 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 4 9 -1.</_><_>10 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 4 -1.</_><_>11 0 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 5 2 -1.</_><_>8 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 11 8 -1.</_><_>8 4 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 13 15 -1.</_><_>8 5 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 4 4 -1.</_><_>8 1 2 2 2.</_><_>10 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 6 10 -1.</_><_>8 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 7 22 -1.</_><_>8 12 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 9 10 -1.</_><_>8 6 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 6 2 -1.</_><_>10 2 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 2 15 -1.</_><_>8 7 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 8 2 -1.</_><_>12 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 15 12 -1.</_><_>13 2 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 9 4 -1.</_><_>11 3 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 4 6 -1.</_><_>10 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 4 16 -1.</_><_>8 12 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 16 12 -1.</_><_>8 4 8 6 2.</_><_>16 10 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 4 7 -1.</_><_>10 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 7 18 -1.</_><_>8 14 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 2 2 -1.</_><_>8 6 1 1 2.</_><_>9 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 4 3 -1.</_><_>10 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 6 2 -1.</_><_>8 6 3 1 2.</_><_>11 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 1 2 -1.</_><_>8 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 1 6 -1.</_><_>8 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 2 4 -1.</_><_>8 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 3 6 -1.</_><_>8 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 10 14 -1.</_><_>13 7 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 16 6 -1.</_><_>8 7 8 3 2.</_><_>16 10 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 2 1 -1.</_><_>9 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 3 4 -1.</_><_>8 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 7 4 -1.</_><_>8 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 10 6 -1.</_><_>8 10 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 13 6 -1.</_><_>8 10 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 6 -1.</_><_>8 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 2 1 -1.</_><_>9 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 1 6 -1.</_><_>8 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 6 4 -1.</_><_>8 10 3 2 2.</_><_>11 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 3 9 -1.</_><_>8 13 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 6 -1.</_><_>8 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 9 4 -1.</_><_>8 12 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 10 9 -1.</_><_>8 13 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 2 1 -1.</_><_>9 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 2 2 -1.</_><_>8 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 4 -1.</_><_>8 11 2 2 2.</_><_>10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 9 8 -1.</_><_>11 11 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 6 12 -1.</_><_>8 15 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 10 12 -1.</_><_>8 15 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 3 6 -1.</_><_>8 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 4 -1.</_><_>8 12 5 2 2.</_><_>13 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 9 4 -1.</_><_>8 14 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 9 9 -1.</_><_>8 15 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 3 -1.</_><_>8 13 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 6 4 -1.</_><_>8 13 3 2 2.</_><_>11 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 4 2 -1.</_><_>8 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 8 4 -1.</_><_>8 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 11 6 -1.</_><_>8 16 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 3 6 -1.</_><_>8 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 9 4 -1.</_><_>8 16 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 11 9 -1.</_><_>8 17 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 2 2 -1.</_><_>8 15 1 1 2.</_><_>9 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 4 4 -1.</_><_>8 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 8 6 -1.</_><_>8 18 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 9 4 -1.</_><_>8 17 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 9 9 -1.</_><_>8 18 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 12 2 -1.</_><_>12 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 7 6 -1.</_><_>8 19 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 17 4 1 -1.</_><_>10 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 8 6 -1.</_><_>8 18 4 3 2.</_><_>12 21 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 8 6 -1.</_><_>8 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 16 6 -1.</_><_>8 18 8 3 2.</_><_>16 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 11 6 -1.</_><_>8 20 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 13 6 -1.</_><_>8 20 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 19 8 4 -1.</_><_>8 21 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 1 2 -1.</_><_>8 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 2 2 -1.</_><_>8 21 1 1 2.</_><_>9 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 6 -1.</_><_>9 0 2 3 2.</_><_>11 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 5 -1.</_><_>11 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 6 12 -1.</_><_>11 0 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 6 1 -1.</_><_>12 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 6 2 -1.</_><_>9 0 3 1 2.</_><_>12 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 3 8 -1.</_><_>9 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 5 8 -1.</_><_>9 4 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 7 6 -1.</_><_>9 2 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 15 13 -1.</_><_>14 1 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 2 3 -1.</_><_>9 4 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 12 2 -1.</_><_>9 3 6 1 2.</_><_>15 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 6 9 -1.</_><_>12 4 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 6 7 -1.</_><_>12 5 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 2 1 -1.</_><_>10 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 1 9 -1.</_><_>9 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 12 4 -1.</_><_>15 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 2 -1.</_><_>9 7 1 1 2.</_><_>10 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 6 11 -1.</_><_>11 7 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 1 2 -1.</_><_>9 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 2 -1.</_><_>10 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 6 -1.</_><_>9 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 15 -1.</_><_>9 13 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 14 6 -1.</_><_>9 8 7 3 2.</_><_>16 11 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 1 2 -1.</_><_>9 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 2 -1.</_><_>9 9 1 1 2.</_><_>10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 2 -1.</_><_>9 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 11 -1.</_><_>11 9 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 3 9 -1.</_><_>9 12 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 4 6 -1.</_><_>9 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 5 9 -1.</_><_>9 12 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 7 3 -1.</_><_>9 10 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 2 2 -1.</_><_>9 10 1 1 2.</_><_>10 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 2 4 -1.</_><_>9 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 5 12 -1.</_><_>9 14 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 6 2 -1.</_><_>9 11 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 2 4 -1.</_><_>9 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 8 12 -1.</_><_>9 15 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 10 6 -1.</_><_>9 13 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 2 2 -1.</_><_>9 12 1 1 2.</_><_>10 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 1 6 -1.</_><_>9 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 2 4 -1.</_><_>9 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 3 6 -1.</_><_>9 15 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 4 6 -1.</_><_>9 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 15 12 -1.</_><_>14 12 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 7 12 -1.</_><_>9 16 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 6 2 -1.</_><_>11 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 3 4 -1.</_><_>9 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 3 6 -1.</_><_>9 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 4 4 -1.</_><_>9 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 6 4 -1.</_><_>9 14 3 2 2.</_><_>12 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 8 6 -1.</_><_>9 14 4 3 2.</_><_>13 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 12 4 -1.</_><_>13 14 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 13 3 -1.</_><_>9 15 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 3 1 -1.</_><_>10 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 5 9 -1.</_><_>9 18 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 4 3 -1.</_><_>9 17 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 5 8 -1.</_><_>9 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 4 6 -1.</_><_>9 20 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 9 6 -1.</_><_>9 20 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 6 1 -1.</_><_>11 21 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 4 3 -1.</_><_>11 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 23 3 1 -1.</_><_>10 23 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 5 10 -1.</_><_>10 5 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 13 6 -1.</_><_>10 2 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 6 1 -1.</_><_>13 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 4 6 -1.</_><_>10 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 10 -1.</_><_>10 1 6 5 2.</_><_>16 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 14 4 -1.</_><_>10 2 7 2 2.</_><_>17 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 2 1 -1.</_><_>11 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 4 2 -1.</_><_>10 4 2 1 2.</_><_>12 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 4 9 -1.</_><_>12 4 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 10 10 -1.</_><_>15 4 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 12 12 -1.</_><_>10 4 6 6 2.</_><_>16 10 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 6 12 -1.</_><_>12 5 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 10 9 -1.</_><_>10 8 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 2 6 -1.</_><_>10 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 6 8 -1.</_><_>13 6 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 1 2 -1.</_><_>10 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 3 12 -1.</_><_>11 7 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 3 2 -1.</_><_>10 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 3 6 -1.</_><_>11 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 2 -1.</_><_>10 9 1 1 2.</_><_>11 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 3 6 -1.</_><_>10 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 4 6 -1.</_><_>10 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 8 2 -1.</_><_>10 10 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 1 2 -1.</_><_>10 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 6 -1.</_><_>10 10 2 3 2.</_><_>12 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 3 6 -1.</_><_>10 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 6 4 -1.</_><_>10 10 3 2 2.</_><_>13 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 6 -1.</_><_>10 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 2 -1.</_><_>10 11 1 1 2.</_><_>11 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 4 -1.</_><_>10 11 1 2 2.</_><_>11 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 4 4 -1.</_><_>10 11 2 2 2.</_><_>12 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 9 -1.</_><_>10 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 5 3 -1.</_><_>10 12 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 6 6 -1.</_><_>10 13 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 2 4 -1.</_><_>10 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 2 9 -1.</_><_>10 15 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 5 9 -1.</_><_>10 15 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 3 4 -1.</_><_>10 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 3 6 -1.</_><_>10 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 5 6 -1.</_><_>10 15 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 2 2 -1.</_><_>10 14 1 1 2.</_><_>11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 8 -1.</_><_>10 14 2 4 2.</_><_>12 18 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 10 -1.</_><_>10 14 2 5 2.</_><_>12 19 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 5 9 -1.</_><_>10 17 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 6 6 -1.</_><_>10 16 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 2 2 -1.</_><_>10 15 1 1 2.</_><_>11 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 2 4 -1.</_><_>10 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 4 6 -1.</_><_>10 15 2 3 2.</_><_>12 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 6 4 -1.</_><_>10 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 2 2 -1.</_><_>10 16 1 1 2.</_><_>11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 3 1 -1.</_><_>11 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 4 4 -1.</_><_>10 19 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 3 5 -1.</_><_>11 18 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 6 -1.</_><_>10 20 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 1 2 -1.</_><_>10 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 4 4 -1.</_><_>10 20 2 2 2.</_><_>12 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 6 4 -1.</_><_>10 20 3 2 2.</_><_>13 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 7 4 -1.</_><_>10 22 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 4 1 -1.</_><_>12 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 4 2 -1.</_><_>12 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 22 1 2 -1.</_><_>10 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 2 8 -1.</_><_>11 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 2 24 -1.</_><_>11 12 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 6 18 -1.</_><_>11 0 3 9 2.</_><_>14 9 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 8 3 -1.</_><_>15 0 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 12 17 -1.</_><_>15 0 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 12 4 -1.</_><_>11 0 6 2 2.</_><_>17 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 12 6 -1.</_><_>11 0 6 3 2.</_><_>17 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 4 18 -1.</_><_>11 1 2 9 2.</_><_>13 10 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 3 21 -1.</_><_>11 8 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 3 4 -1.</_><_>12 2 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 12 8 -1.</_><_>11 2 6 4 2.</_><_>17 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 12 12 -1.</_><_>11 2 6 6 2.</_><_>17 8 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 4 2 -1.</_><_>13 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 4 14 -1.</_><_>11 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 2 2 -1.</_><_>11 5 1 1 2.</_><_>12 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 6 2 -1.</_><_>14 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 1 -1.</_><_>12 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 3 -1.</_><_>11 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 4 -1.</_><_>11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 3 3 -1.</_><_>11 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 6 8 -1.</_><_>14 6 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 4 -1.</_><_>11 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 2 4 -1.</_><_>11 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 4 6 -1.</_><_>11 10 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 4 -1.</_><_>11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 6 -1.</_><_>11 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 6 -1.</_><_>11 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 4 6 -1.</_><_>11 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 4 -1.</_><_>11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 4 -1.</_><_>11 9 2 2 2.</_><_>13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 4 -1.</_><_>11 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 6 -1.</_><_>11 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 9 -1.</_><_>11 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 9 -1.</_><_>11 13 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 12 -1.</_><_>11 14 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 2 -1.</_><_>11 11 1 1 2.</_><_>12 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 1 4 -1.</_><_>11 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 6 -1.</_><_>11 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 3 6 -1.</_><_>11 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 3 9 -1.</_><_>11 14 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 7 9 -1.</_><_>11 14 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 1 12 -1.</_><_>11 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 6 -1.</_><_>11 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 8 4 -1.</_><_>11 12 4 2 2.</_><_>15 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 2 6 -1.</_><_>11 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 6 6 -1.</_><_>13 14 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 9 6 -1.</_><_>14 14 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 12 6 -1.</_><_>15 14 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 3 1 -1.</_><_>12 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 12 6 -1.</_><_>11 15 6 3 2.</_><_>17 18 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 2 2 -1.</_><_>11 16 1 1 2.</_><_>12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 6 3 -1.</_><_>13 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 3 1 -1.</_><_>12 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 3 2 -1.</_><_>12 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 2 2 -1.</_><_>11 18 1 1 2.</_><_>12 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 6 6 -1.</_><_>11 21 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 4 4 -1.</_><_>11 19 2 2 2.</_><_>13 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 4 4 -1.</_><_>11 21 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 21 1 2 -1.</_><_>11 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 22 2 2 -1.</_><_>11 22 1 1 2.</_><_>12 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 6 1 -1.</_><_>13 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 6 1 -1.</_><_>14 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 4 4 -1.</_><_>14 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 6 7 -1.</_><_>14 0 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 10 1 -1.</_><_>17 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 1 6 -1.</_><_>12 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 4 12 -1.</_><_>12 5 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 4 12 -1.</_><_>14 2 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 3 12 15 -1.</_><_>16 3 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 11 -1.</_><_>16 4 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 12 -1.</_><_>16 4 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 15 -1.</_><_>16 4 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 9 6 -1.</_><_>12 6 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 10 6 -1.</_><_>12 7 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 1 2 -1.</_><_>12 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 6 4 -1.</_><_>15 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 9 6 -1.</_><_>15 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 6 7 -1.</_><_>15 6 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 2 -1.</_><_>16 6 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 12 -1.</_><_>12 6 6 6 2.</_><_>18 12 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 3 6 -1.</_><_>12 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 5 6 -1.</_><_>12 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 3 -1.</_><_>18 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 1 -1.</_><_>13 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 1 6 -1.</_><_>12 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 3 6 -1.</_><_>12 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 1 12 -1.</_><_>12 13 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 6 -1.</_><_>12 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 12 -1.</_><_>12 13 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 12 3 -1.</_><_>16 9 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 1 -1.</_><_>13 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 2 -1.</_><_>12 10 1 1 2.</_><_>13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 4 -1.</_><_>12 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 6 -1.</_><_>12 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 9 -1.</_><_>12 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 3 6 -1.</_><_>12 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 6 -1.</_><_>12 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 2 6 -1.</_><_>12 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 4 6 -1.</_><_>12 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 2 4 -1.</_><_>12 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 9 4 -1.</_><_>12 14 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 3 4 -1.</_><_>12 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 6 4 -1.</_><_>12 13 3 2 2.</_><_>15 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 4 2 -1.</_><_>12 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 4 4 -1.</_><_>12 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 6 2 -1.</_><_>12 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 2 2 -1.</_><_>12 14 1 1 2.</_><_>13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 1 6 -1.</_><_>12 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 12 1 -1.</_><_>16 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 2 -1.</_><_>12 15 1 1 2.</_><_>13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 12 7 -1.</_><_>16 15 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 2 2 -1.</_><_>12 16 1 1 2.</_><_>13 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 6 3 -1.</_><_>14 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 10 6 -1.</_><_>12 16 5 3 2.</_><_>17 19 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 3 4 -1.</_><_>12 19 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 4 3 -1.</_><_>12 18 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 10 6 -1.</_><_>12 17 5 3 2.</_><_>17 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 6 1 -1.</_><_>14 18 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 6 3 -1.</_><_>12 19 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 19 2 2 -1.</_><_>12 19 1 1 2.</_><_>13 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 21 12 2 -1.</_><_>12 22 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 2 18 -1.</_><_>13 0 1 9 2.</_><_>14 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 7 -1.</_><_>15 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 8 -1.</_><_>15 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 3 12 -1.</_><_>13 4 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 10 1 -1.</_><_>18 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 8 4 -1.</_><_>13 2 4 2 2.</_><_>17 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 10 8 -1.</_><_>13 2 5 4 2.</_><_>18 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 6 19 -1.</_><_>15 3 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 4 1 2 -1.</_><_>13 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 4 2 -1.</_><_>15 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 10 6 -1.</_><_>18 5 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 2 1 -1.</_><_>14 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 1 2 -1.</_><_>13 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 1 15 -1.</_><_>13 12 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 2 4 -1.</_><_>13 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 11 2 -1.</_><_>13 8 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 1 9 -1.</_><_>13 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 6 9 -1.</_><_>13 11 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 1 6 -1.</_><_>13 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 2 -1.</_><_>13 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 4 -1.</_><_>13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 6 -1.</_><_>13 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 1 14 -1.</_><_>13 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 6 -1.</_><_>13 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 6 6 -1.</_><_>13 10 3 3 2.</_><_>16 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 4 6 -1.</_><_>13 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 8 9 -1.</_><_>13 13 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 1 3 -1.</_><_>13 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 3 2 -1.</_><_>13 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 6 4 -1.</_><_>13 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 2 -1.</_><_>13 12 1 1 2.</_><_>14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 2 2 -1.</_><_>13 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 3 6 -1.</_><_>13 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 3 7 -1.</_><_>14 14 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 2 6 -1.</_><_>13 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 3 6 -1.</_><_>13 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 4 6 -1.</_><_>13 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 2 2 -1.</_><_>13 15 1 1 2.</_><_>14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 2 6 -1.</_><_>13 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 10 8 -1.</_><_>13 15 5 4 2.</_><_>18 19 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 16 3 1 -1.</_><_>14 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 2 1 -1.</_><_>14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 2 2 -1.</_><_>13 17 1 1 2.</_><_>14 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 6 3 -1.</_><_>15 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 2 3 -1.</_><_>13 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 9 4 -1.</_><_>16 18 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 21 2 3 -1.</_><_>13 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 21 10 2 -1.</_><_>13 22 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 2 24 -1.</_><_>14 0 1 12 2.</_><_>15 12 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 13 -1.</_><_>16 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 16 -1.</_><_>16 0 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 3 15 -1.</_><_>14 5 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 8 6 -1.</_><_>14 0 4 3 2.</_><_>18 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 1 -1.</_><_>19 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 4 -1.</_><_>14 0 5 2 2.</_><_>19 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 5 8 -1.</_><_>14 4 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 14 -1.</_><_>14 0 5 7 2.</_><_>19 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 3 -1.</_><_>14 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 3 21 -1.</_><_>15 1 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 4 11 -1.</_><_>16 1 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 6 4 -1.</_><_>14 1 3 2 2.</_><_>17 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 8 12 -1.</_><_>18 1 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 8 12 -1.</_><_>18 3 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 8 4 -1.</_><_>14 4 4 2 2.</_><_>18 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 1 8 -1.</_><_>14 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 2 2 -1.</_><_>14 6 1 1 2.</_><_>15 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 1 4 -1.</_><_>14 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 6 3 -1.</_><_>14 9 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 1 4 -1.</_><_>14 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 6 -1.</_><_>14 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 9 -1.</_><_>14 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 10 6 -1.</_><_>14 9 5 3 2.</_><_>19 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 2 4 -1.</_><_>14 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 10 14 -1.</_><_>19 10 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 1 6 -1.</_><_>14 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 6 -1.</_><_>14 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 6 5 -1.</_><_>16 11 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 3 4 -1.</_><_>14 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 2 2 -1.</_><_>14 12 1 1 2.</_><_>15 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 4 6 -1.</_><_>14 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 5 4 -1.</_><_>14 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 2 1 -1.</_><_>15 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 2 6 -1.</_><_>14 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 3 6 -1.</_><_>14 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 9 6 -1.</_><_>17 13 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 4 4 -1.</_><_>14 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 2 2 -1.</_><_>14 14 1 1 2.</_><_>15 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 3 4 -1.</_><_>14 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 9 5 -1.</_><_>17 14 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 9 6 -1.</_><_>17 14 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 1 2 -1.</_><_>14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 2 2 -1.</_><_>14 15 1 1 2.</_><_>15 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 3 9 -1.</_><_>15 15 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 9 5 -1.</_><_>17 15 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 9 5 -1.</_><_>17 16 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 8 8 -1.</_><_>14 16 4 4 2.</_><_>18 20 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 6 6 -1.</_><_>16 17 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 10 2 -1.</_><_>14 17 5 1 2.</_><_>19 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 20 10 2 -1.</_><_>14 20 5 1 2.</_><_>19 21 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 21 1 2 -1.</_><_>14 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 1 2 -1.</_><_>14 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 10 2 -1.</_><_>14 23 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 4 14 -1.</_><_>17 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 6 -1.</_><_>15 0 3 3 2.</_><_>18 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 14 -1.</_><_>15 0 3 7 2.</_><_>18 7 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 16 -1.</_><_>15 0 3 8 2.</_><_>18 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 3 24 -1.</_><_>15 12 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 15 -1.</_><_>18 0 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 4 13 -1.</_><_>17 1 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 9 12 -1.</_><_>18 2 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 8 8 -1.</_><_>15 2 4 4 2.</_><_>19 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 2 2 -1.</_><_>15 3 1 1 2.</_><_>16 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 4 9 -1.</_><_>17 3 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 1 3 -1.</_><_>15 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 12 -1.</_><_>18 4 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 4 7 -1.</_><_>17 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 9 9 -1.</_><_>18 5 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 8 2 -1.</_><_>19 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 9 10 -1.</_><_>18 6 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 9 7 -1.</_><_>18 7 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 9 14 -1.</_><_>18 7 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 2 6 -1.</_><_>15 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 3 12 -1.</_><_>15 12 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 9 13 -1.</_><_>18 9 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 2 2 -1.</_><_>15 10 1 1 2.</_><_>16 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 2 4 -1.</_><_>15 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 9 12 -1.</_><_>18 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 4 6 -1.</_><_>15 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 3 2 -1.</_><_>15 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 3 4 -1.</_><_>15 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 9 11 -1.</_><_>18 11 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 8 5 -1.</_><_>19 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 5 4 -1.</_><_>15 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 1 2 -1.</_><_>15 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 2 2 -1.</_><_>15 13 1 1 2.</_><_>16 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 6 -1.</_><_>18 13 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 11 -1.</_><_>18 13 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 6 2 -1.</_><_>15 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 2 2 -1.</_><_>15 14 1 1 2.</_><_>16 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 1 4 -1.</_><_>15 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 4 4 -1.</_><_>15 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 17 2 2 -1.</_><_>15 17 1 1 2.</_><_>16 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 18 2 1 -1.</_><_>16 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 1 3 -1.</_><_>15 22 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 6 2 -1.</_><_>15 22 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 7 2 -1.</_><_>15 22 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 1 2 -1.</_><_>15 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 23 6 1 -1.</_><_>17 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 1 3 -1.</_><_>16 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 2 2 -1.</_><_>16 0 1 1 2.</_><_>17 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 6 15 -1.</_><_>19 0 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 8 1 -1.</_><_>20 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 2 2 -1.</_><_>16 1 1 1 2.</_><_>17 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 6 12 -1.</_><_>16 1 3 6 2.</_><_>19 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 3 3 -1.</_><_>17 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 3 7 -1.</_><_>17 2 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 4 22 -1.</_><_>16 13 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 5 12 -1.</_><_>16 7 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 4 8 18 -1.</_><_>16 4 4 9 2.</_><_>20 13 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 1 2 -1.</_><_>16 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 3 8 -1.</_><_>17 6 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 7 2 1 -1.</_><_>17 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 2 16 -1.</_><_>16 16 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 4 6 -1.</_><_>16 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 8 8 -1.</_><_>20 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 8 15 -1.</_><_>20 8 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 5 9 -1.</_><_>16 11 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 4 8 -1.</_><_>18 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 6 1 -1.</_><_>19 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 2 2 -1.</_><_>16 10 1 1 2.</_><_>17 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 3 11 -1.</_><_>17 10 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 2 6 -1.</_><_>16 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 3 6 -1.</_><_>16 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 4 2 -1.</_><_>16 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 8 7 -1.</_><_>20 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 12 6 4 -1.</_><_>18 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 13 2 2 -1.</_><_>16 13 1 1 2.</_><_>17 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 2 10 -1.</_><_>16 19 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 6 9 -1.</_><_>18 14 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 15 2 2 -1.</_><_>16 15 1 1 2.</_><_>17 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 16 6 8 -1.</_><_>18 16 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 17 1 2 -1.</_><_>16 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 20 8 4 -1.</_><_>16 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 2 3 -1.</_><_>16 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 6 3 -1.</_><_>16 22 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 2 2 -1.</_><_>16 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 23 6 1 -1.</_><_>19 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 4 16 -1.</_><_>19 1 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 2 2 -1.</_><_>17 2 1 1 2.</_><_>18 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 2 13 -1.</_><_>18 2 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 3 7 -1.</_><_>18 3 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 3 9 -1.</_><_>18 3 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 5 2 2 -1.</_><_>17 5 1 1 2.</_><_>18 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 1 2 -1.</_><_>17 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 7 3 2 -1.</_><_>18 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 8 4 12 -1.</_><_>19 8 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 3 9 -1.</_><_>17 12 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 1 2 -1.</_><_>17 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 2 8 -1.</_><_>17 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 1 4 -1.</_><_>17 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 1 6 -1.</_><_>17 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 5 4 -1.</_><_>17 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 13 2 2 -1.</_><_>17 13 1 1 2.</_><_>18 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 14 2 2 -1.</_><_>17 14 1 1 2.</_><_>18 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 14 1 4 -1.</_><_>17 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 17 2 2 -1.</_><_>17 17 1 1 2.</_><_>18 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 18 3 6 -1.</_><_>17 20 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 20 2 2 -1.</_><_>17 20 1 1 2.</_><_>18 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 23 4 1 -1.</_><_>19 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 19 -1.</_><_>20 0 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 3 18 -1.</_><_>19 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 4 6 -1.</_><_>18 2 2 3 2.</_><_>20 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 6 17 -1.</_><_>20 2 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 6 2 -1.</_><_>21 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 6 3 -1.</_><_>21 2 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 12 -1.</_><_>20 3 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 16 -1.</_><_>20 3 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 4 4 -1.</_><_>18 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 2 14 -1.</_><_>18 4 1 7 2.</_><_>19 11 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 6 14 -1.</_><_>20 4 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 2 6 -1.</_><_>18 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 6 4 -1.</_><_>18 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 6 12 -1.</_><_>18 10 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 1 12 -1.</_><_>18 11 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 6 10 -1.</_><_>20 7 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 6 14 -1.</_><_>21 7 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 16 -1.</_><_>20 8 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 14 -1.</_><_>18 8 3 7 2.</_><_>21 15 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 15 -1.</_><_>21 8 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 4 4 -1.</_><_>18 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 8 -1.</_><_>18 12 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 9 -1.</_><_>20 9 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 15 -1.</_><_>20 9 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 6 7 -1.</_><_>20 10 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 6 12 -1.</_><_>20 10 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 6 4 -1.</_><_>18 12 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 6 4 -1.</_><_>18 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 6 7 -1.</_><_>20 12 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 13 4 7 -1.</_><_>20 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 3 5 -1.</_><_>19 14 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 16 3 5 -1.</_><_>19 16 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 20 2 2 -1.</_><_>18 20 1 1 2.</_><_>19 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 1 2 -1.</_><_>18 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 6 1 -1.</_><_>21 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 23 6 1 -1.</_><_>20 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 23 6 1 -1.</_><_>21 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 4 2 -1.</_><_>21 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 3 4 8 -1.</_><_>19 3 2 4 2.</_><_>21 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 4 2 2 -1.</_><_>19 4 1 1 2.</_><_>20 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 6 2 2 -1.</_><_>19 6 1 1 2.</_><_>20 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 7 4 8 -1.</_><_>19 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 11 2 2 -1.</_><_>19 11 1 1 2.</_><_>20 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 11 5 6 -1.</_><_>19 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 13 2 2 -1.</_><_>19 13 1 1 2.</_><_>20 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 19 2 2 -1.</_><_>19 20 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 22 2 2 -1.</_><_>19 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 1 -1.</_><_>22 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 2 -1.</_><_>22 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>22 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 24 -1.</_><_>22 0 2 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 3 4 -1.</_><_>20 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 2 -1.</_><_>20 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 2 22 -1.</_><_>20 1 1 11 2.</_><_>21 12 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 3 11 -1.</_><_>21 2 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 3 21 -1.</_><_>21 3 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 3 -1.</_><_>22 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 2 1 -1.</_><_>21 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 2 -1.</_><_>22 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 5 4 2 -1.</_><_>22 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 6 3 1 -1.</_><_>21 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 2 2 -1.</_><_>20 7 1 1 2.</_><_>21 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 2 2 -1.</_><_>20 9 1 1 2.</_><_>21 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 10 2 2 -1.</_><_>20 10 1 1 2.</_><_>21 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 10 3 4 -1.</_><_>20 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 11 3 5 -1.</_><_>21 11 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 13 3 1 -1.</_><_>21 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 14 3 10 -1.</_><_>21 14 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 16 4 8 -1.</_><_>20 20 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 17 1 2 -1.</_><_>20 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 2 4 -1.</_><_>20 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 1 2 -1.</_><_>20 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 4 4 -1.</_><_>22 20 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 1 2 -1.</_><_>20 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 23 4 1 -1.</_><_>22 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 1 24 -1.</_><_>21 12 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 1 3 2 -1.</_><_>22 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 1 3 17 -1.</_><_>22 1 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 4 1 12 -1.</_><_>21 8 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 4 2 6 -1.</_><_>22 4 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 4 3 13 -1.</_><_>22 4 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 2 5 -1.</_><_>22 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 3 6 -1.</_><_>22 5 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 3 6 -1.</_><_>22 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 7 3 1 -1.</_><_>22 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 9 3 8 -1.</_><_>22 9 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 11 3 6 -1.</_><_>22 11 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 15 2 2 -1.</_><_>21 15 1 1 2.</_><_>22 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 17 3 3 -1.</_><_>22 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 20 2 4 -1.</_><_>21 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 1 2 -1.</_><_>22 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 4 -1.</_><_>22 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 20 -1.</_><_>22 11 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 2 2 1 -1.</_><_>23 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 1 -1.</_><_>23 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 3 -1.</_><_>23 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 11 -1.</_><_>23 4 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 1 -1.</_><_>23 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 6 -1.</_><_>23 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 7 1 2 -1.</_><_>22 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 10 2 3 -1.</_><_>23 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 13 2 2 -1.</_><_>23 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 15 2 2 -1.</_><_>22 15 1 1 2.</_><_>23 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 20 2 4 -1.</_><_>23 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 8 -1.</_><_>23 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 24 -1.</_><_>23 12 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 1 1 10 -1.</_><_>23 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 2 1 4 -1.</_><_>23 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 16 -1.</_><_>23 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 20 -1.</_><_>23 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 5 1 6 -1.</_><_>23 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 6 1 12 -1.</_><_>23 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 13 1 8 -1.</_><_>23 17 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 16 1 8 -1.</_><_>23 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 22 1 2 -1.</_><_>23 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
