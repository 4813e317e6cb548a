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
      <stageThreshold>-1.6218526</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 534 -0.097162664</internalNodes>
          <leafValues>0.73941845 -0.7511582</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.13292053</internalNodes>
          <leafValues>-0.5366763 0.57608193</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.13431755</internalNodes>
          <leafValues>-0.34683976 0.588191</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.012125645</internalNodes>
          <leafValues>-0.29314634 0.39766788</leafValues></_>
        <_>
          <internalNodes>0 -1 704 0.0069145197</internalNodes>
          <leafValues>0.1150343 -0.85465264</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.0070294314</internalNodes>
          <leafValues>-0.7755885 0.09649135</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.00459625</internalNodes>
          <leafValues>0.09202614 -0.8732523</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.09606968</internalNodes>
          <leafValues>-0.17650285 0.8683254</leafValues></_>
        <_>
          <internalNodes>0 -1 915 0.004505925</internalNodes>
          <leafValues>0.17891899 -0.9176774</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.5653874</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 593 -0.117674455</internalNodes>
          <leafValues>0.6201633 -0.68720055</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.11364652</internalNodes>
          <leafValues>-0.46646938 0.5471069</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.05139362</internalNodes>
          <leafValues>-0.44391146 0.43082157</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.03480392</internalNodes>
          <leafValues>0.37954688 -0.2768158</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.0032264723</internalNodes>
          <leafValues>0.1127911 -0.82768136</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.007928027</internalNodes>
          <leafValues>-0.740488 0.075176485</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.02205887</internalNodes>
          <leafValues>-0.7944956 0.074657135</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.000629263</internalNodes>
          <leafValues>0.23631458 -0.2726702</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.0090828845</internalNodes>
          <leafValues>0.070538364 -0.704172</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.08560131</internalNodes>
          <leafValues>0.4161901 -0.16723926</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.082536444</internalNodes>
          <leafValues>0.46333447 -0.16767317</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.5130383</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 535 -0.1726658</internalNodes>
          <leafValues>0.6524338 -0.52664113</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.05441983</internalNodes>
          <leafValues>-0.37633002 0.5472335</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.0031972108</internalNodes>
          <leafValues>-0.4581207 0.33451235</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0020894564</internalNodes>
          <leafValues>0.31935963 -0.431217</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.024380676</internalNodes>
          <leafValues>0.3111367 -0.33478442</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.007748754</internalNodes>
          <leafValues>-0.8707586 0.05838511</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.008428864</internalNodes>
          <leafValues>0.05742522 -0.88476664</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.0116362255</internalNodes>
          <leafValues>0.062527135 -0.8061836</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.00030662623</internalNodes>
          <leafValues>-0.19509946 0.28799605</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.011522366</internalNodes>
          <leafValues>-0.7294538 0.07384476</leafValues></_>
        <_>
          <internalNodes>0 -1 985 0.012422595</internalNodes>
          <leafValues>0.05646141 -0.85602677</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.004994991</internalNodes>
          <leafValues>0.06452418 -0.57939917</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.0011384736</internalNodes>
          <leafValues>0.23735632 -0.22032888</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.20283803</internalNodes>
          <leafValues>-0.06640163 0.82953614</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.0010526883</internalNodes>
          <leafValues>-0.19516851 0.265032</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.5597496</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 52 0.14822832</internalNodes>
          <leafValues>-0.49310777 0.5155084</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.17798951</internalNodes>
          <leafValues>0.47091526 -0.40122396</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0045099836</internalNodes>
          <leafValues>0.35385472 -0.22031079</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0010289142</internalNodes>
          <leafValues>0.20535621 -0.32784632</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.0054552373</internalNodes>
          <leafValues>-0.65025353 0.049137723</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.011236071</internalNodes>
          <leafValues>0.355352 -0.1788243</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.028443571</internalNodes>
          <leafValues>-0.109692946 0.49331093</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.007381305</internalNodes>
          <leafValues>0.083891936 -0.5679763</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.1504594</internalNodes>
          <leafValues>-0.06453148 0.7983725</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.01119081</internalNodes>
          <leafValues>-0.1522511 0.3848032</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.005548481</internalNodes>
          <leafValues>-0.7299589 0.08827804</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.008405372</internalNodes>
          <leafValues>-0.17667842 0.27765334</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.085967556</internalNodes>
          <leafValues>-0.16001585 0.27787647</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.016470734</internalNodes>
          <leafValues>0.03429927 -0.8507865</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.007436093</internalNodes>
          <leafValues>0.04099805 -0.8863511</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0068603777</internalNodes>
          <leafValues>-0.7943945 0.04044455</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.004245392</internalNodes>
          <leafValues>0.03203004 -0.82758987</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.19916171</internalNodes>
          <leafValues>-0.10593902 0.3909391</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.0011861775</internalNodes>
          <leafValues>0.22325875 -0.2305816</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.022048343</internalNodes>
          <leafValues>0.41657552 -0.11089359</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.008164896</internalNodes>
          <leafValues>0.05154693 -0.9003625</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.004296298</internalNodes>
          <leafValues>-0.76308703 0.034287978</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0005611107</internalNodes>
          <leafValues>0.20943412 -0.17447136</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.12613995</internalNodes>
          <leafValues>0.60221153 -0.06530083</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.038918335</internalNodes>
          <leafValues>-0.08952805 0.42182773</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0064891665</internalNodes>
          <leafValues>-0.718375 0.057600476</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.011528623</internalNodes>
          <leafValues>0.19043037 -0.19694771</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.3744074</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 0.20100789</internalNodes>
          <leafValues>-0.48211354 0.448737</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.0044001583</internalNodes>
          <leafValues>0.28743973 -0.45767328</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.12571472</internalNodes>
          <leafValues>-0.37450936 0.33696193</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.036676064</internalNodes>
          <leafValues>-0.14985026 0.41755146</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 0.044872195</internalNodes>
          <leafValues>-0.17235684 0.47582516</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.006205622</internalNodes>
          <leafValues>-0.66278195 0.14734861</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0009832537</internalNodes>
          <leafValues>0.19459134 -0.2917758</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.026208133</internalNodes>
          <leafValues>0.43045154 -0.17509717</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.011561509</internalNodes>
          <leafValues>-0.62589496 0.099224985</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.016629964</internalNodes>
          <leafValues>-0.18797334 0.27853417</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.015875475</internalNodes>
          <leafValues>-0.12215744 0.39527285</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.0046077254</internalNodes>
          <leafValues>-0.6110694 0.06248858</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.27466342</internalNodes>
          <leafValues>0.45618206 -0.09635295</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.029264472</internalNodes>
          <leafValues>0.37831315 -0.104026645</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.027816873</internalNodes>
          <leafValues>-0.1479405 0.27388895</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.0020770957</internalNodes>
          <leafValues>0.18527478 -0.21274424</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0049129236</internalNodes>
          <leafValues>-0.5729584 0.067768835</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0030070907</internalNodes>
          <leafValues>-0.86629176 0.039679706</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.011295715</internalNodes>
          <leafValues>0.27544212 -0.15705262</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.33394617</internalNodes>
          <leafValues>-0.033534635 0.8602778</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.011648414</internalNodes>
          <leafValues>0.44699606 -0.0677423</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 0.007772788</internalNodes>
          <leafValues>0.05227481 -0.695649</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.0067397715</internalNodes>
          <leafValues>-0.48174626 0.05813017</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.01569597</internalNodes>
          <leafValues>-0.19261874 0.16369288</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0005985652</internalNodes>
          <leafValues>-0.14617142 0.21643624</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.010603355</internalNodes>
          <leafValues>0.34933832 -0.09428002</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.00032846682</internalNodes>
          <leafValues>0.14732382 -0.22478135</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.002745289</internalNodes>
          <leafValues>-0.15060367 0.22552168</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.0074986573</internalNodes>
          <leafValues>0.2730088 -0.12851262</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.3086231</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 289 0.15567121</internalNodes>
          <leafValues>-0.4487932 0.4171343</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.049066365</internalNodes>
          <leafValues>-0.4005312 0.27844635</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.00334498</internalNodes>
          <leafValues>0.20739533 -0.40706968</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.023138952</internalNodes>
          <leafValues>0.33911002 -0.1614637</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.00670333</internalNodes>
          <leafValues>0.07195528 -0.553534</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.048808843</internalNodes>
          <leafValues>0.37553084 -0.12312472</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.016596416</internalNodes>
          <leafValues>-0.13949724 0.35528672</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.006128232</internalNodes>
          <leafValues>-0.5754594 0.052981585</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.021754261</internalNodes>
          <leafValues>0.40265688 -0.088267714</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.00095012167</internalNodes>
          <leafValues>0.15139906 -0.21281882</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.005848418</internalNodes>
          <leafValues>-0.58760345 0.07494171</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.012655884</internalNodes>
          <leafValues>-0.0993782 0.34424874</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.09950098</internalNodes>
          <leafValues>0.3966741 -0.10824617</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.27745843</internalNodes>
          <leafValues>-0.030401113 0.8524031</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.16112003</internalNodes>
          <leafValues>0.66049635 -0.016033739</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.006919192</internalNodes>
          <leafValues>0.06712267 -0.4857821</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.11439037</internalNodes>
          <leafValues>-0.14132944 0.19993053</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00043160634</internalNodes>
          <leafValues>0.20727336 -0.1731437</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.004802636</internalNodes>
          <leafValues>-0.6340437 0.047221508</leafValues></_>
        <_>
          <internalNodes>0 -1 157 8.640379e-05</internalNodes>
          <leafValues>-0.16027114 0.18149783</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.0018945572</internalNodes>
          <leafValues>0.120806865 -0.23034282</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 0.00029741524</internalNodes>
          <leafValues>-0.10309943 0.26871672</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.11240341</internalNodes>
          <leafValues>-0.06076313 0.43645924</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.007105509</internalNodes>
          <leafValues>-0.78883934 0.037428983</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.009268801</internalNodes>
          <leafValues>-0.09376842 0.29998636</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.0016611957</internalNodes>
          <leafValues>0.09207739 -0.2800585</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.026227387</internalNodes>
          <leafValues>0.3616878 -0.07410419</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.11228712</internalNodes>
          <leafValues>-0.07317045 0.33323744</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.014038308</internalNodes>
          <leafValues>0.28804758 -0.0875453</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.00078428123</internalNodes>
          <leafValues>0.16969654 -0.1586428</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.0030331095</internalNodes>
          <leafValues>-0.46510345 0.059598964</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.0058316523</internalNodes>
          <leafValues>0.2373704 -0.12271571</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.022942219</internalNodes>
          <leafValues>-0.09148551 0.3133664</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0052221646</internalNodes>
          <leafValues>-0.71572363 0.03751474</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.013010655</internalNodes>
          <leafValues>-0.11868125 0.2103843</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.41658622</internalNodes>
          <leafValues>-0.029415658 0.82958746</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.12086267</internalNodes>
          <leafValues>0.7212272 -0.02767397</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.006248784</internalNodes>
          <leafValues>-0.7247174 0.03995505</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 -0.004127553</internalNodes>
          <leafValues>0.26250628 -0.09190494</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -0.0026487436</internalNodes>
          <leafValues>-0.26448038 0.089933835</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.0740203</internalNodes>
          <leafValues>0.67302513 -0.032279186</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.015908577</internalNodes>
          <leafValues>-0.07568967 0.2973032</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.0047338367</internalNodes>
          <leafValues>0.11193567 -0.2408061</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.21915802</internalNodes>
          <leafValues>-0.6411187 0.040750463</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.08714461</internalNodes>
          <leafValues>-0.052546736 0.5049441</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-1.292977</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 63 0.08768858</internalNodes>
          <leafValues>-0.35309353 0.42667845</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.0070748655</internalNodes>
          <leafValues>0.22108716 -0.46848133</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.005321404</internalNodes>
          <leafValues>0.244066 -0.25020093</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.010855186</internalNodes>
          <leafValues>-0.5931037 0.13532877</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.025942247</internalNodes>
          <leafValues>-0.22486494 0.26369146</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.09751713</internalNodes>
          <leafValues>-0.08807509 0.59156924</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.016822044</internalNodes>
          <leafValues>-0.14512315 0.2507051</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.374904</internalNodes>
          <leafValues>0.6072502 -0.09317333</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.0064346027</internalNodes>
          <leafValues>-0.39735684 0.10067509</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.0026339223</internalNodes>
          <leafValues>0.16662341 -0.20703062</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.3650905</internalNodes>
          <leafValues>-0.060384795 0.7115793</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.0020350132</internalNodes>
          <leafValues>-0.09988468 0.29967204</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.00056726753</internalNodes>
          <leafValues>-0.17501158 0.2192772</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.0069580935</internalNodes>
          <leafValues>-0.58949757 0.062189423</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.060228825</internalNodes>
          <leafValues>-0.18180749 0.15807515</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.0047790483</internalNodes>
          <leafValues>-0.11808409 0.26356262</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.004388242</internalNodes>
          <leafValues>0.24839947 -0.14647742</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.8698571</internalNodes>
          <leafValues>-0.6566441 0.030016411</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.00033819192</internalNodes>
          <leafValues>0.12941352 -0.22057752</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.0037357626</internalNodes>
          <leafValues>-0.52722454 0.058248308</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.009145338</internalNodes>
          <leafValues>0.32056513 -0.08648507</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.008297001</internalNodes>
          <leafValues>0.039888427 -0.6760175</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.08455491</internalNodes>
          <leafValues>0.3782831 -0.06826271</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.01246783</internalNodes>
          <leafValues>0.12238142 -0.26530257</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.0010042277</internalNodes>
          <leafValues>-0.15562493 0.15450326</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.008094737</internalNodes>
          <leafValues>-0.74309534 0.032195043</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.0034277441</internalNodes>
          <leafValues>-0.22328092 0.09603809</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.011208354</internalNodes>
          <leafValues>0.02416408 -0.790571</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.012923107</internalNodes>
          <leafValues>0.01766939 -0.9314092</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.000382722</internalNodes>
          <leafValues>0.27046522 -0.08073301</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.023226231</internalNodes>
          <leafValues>-0.06879213 0.2939339</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0019086434</internalNodes>
          <leafValues>0.16330162 -0.17347443</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.003243622</internalNodes>
          <leafValues>-0.57744014 0.038140725</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.0032667657</internalNodes>
          <leafValues>0.053802002 -0.36316624</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.00029508153</internalNodes>
          <leafValues>-0.10358894 0.25593975</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.005002853</internalNodes>
          <leafValues>0.028627597 -0.81524765</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.0710244</internalNodes>
          <leafValues>-0.078438126 0.30575383</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.0047174906</internalNodes>
          <leafValues>-0.71601224 0.037755605</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.025815643</internalNodes>
          <leafValues>0.2670083 -0.0980426</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.009847915</internalNodes>
          <leafValues>-0.12723684 0.17852993</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0039736843</internalNodes>
          <leafValues>-0.14374745 0.20800959</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0017026993</internalNodes>
          <leafValues>0.14604445 -0.20969047</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.0011957679</internalNodes>
          <leafValues>0.226276 -0.119607925</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.014194604</internalNodes>
          <leafValues>-0.10122924 0.2488587</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.0038924958</internalNodes>
          <leafValues>-0.10544183 0.21456678</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0037900843</internalNodes>
          <leafValues>0.04186577 -0.5470135</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.0051441127</internalNodes>
          <leafValues>0.023765678 -0.79696196</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.012309979</internalNodes>
          <leafValues>-0.12581576 0.17123613</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0021284493</internalNodes>
          <leafValues>-0.1316468 0.16307874</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.024104562</internalNodes>
          <leafValues>-0.08376784 0.27671668</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00052002753</internalNodes>
          <leafValues>0.12187314 -0.17764066</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.00031743414</internalNodes>
          <leafValues>-0.0843645 0.24443303</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.2518638</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 722 0.07765508</internalNodes>
          <leafValues>-0.51741713 0.28271788</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.0021961385</internalNodes>
          <leafValues>-0.4261844 0.20241892</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0035119848</internalNodes>
          <leafValues>0.20545174 -0.34760237</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 -0.02625103</internalNodes>
          <leafValues>0.42237788 -0.12411583</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.007088423</internalNodes>
          <leafValues>-0.13633882 0.3583745</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.0056016827</internalNodes>
          <leafValues>0.076469146 -0.53200686</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.0014701661</internalNodes>
          <leafValues>-0.19770974 0.20144926</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.0041872393</internalNodes>
          <leafValues>-0.37596482 0.067333356</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0061879745</internalNodes>
          <leafValues>-0.4584678 0.06731259</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.004795872</internalNodes>
          <leafValues>-0.47277087 0.05558921</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.012237026</internalNodes>
          <leafValues>-0.2167785 0.13168426</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.010906974</internalNodes>
          <leafValues>-0.09974149 0.3268533</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.096423194</internalNodes>
          <leafValues>0.34128463 -0.08047547</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.006508452</internalNodes>
          <leafValues>0.0660498 -0.4966362</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.004904463</internalNodes>
          <leafValues>-0.2319723 0.11027295</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.0033448306</internalNodes>
          <leafValues>-0.12783739 0.22740605</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.00027423183</internalNodes>
          <leafValues>0.25356528 -0.096460685</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 5.8021407e-05</internalNodes>
          <leafValues>-0.1339136 0.19442813</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.0074198963</internalNodes>
          <leafValues>-0.649779 0.034252472</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.03476251</internalNodes>
          <leafValues>0.051111065 -0.46792132</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 1.3125401e-05</internalNodes>
          <leafValues>-0.12627563 0.189559</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.008876769</internalNodes>
          <leafValues>0.05790085 -0.51690996</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.013065503</internalNodes>
          <leafValues>-0.39939204 0.060295988</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.001609875</internalNodes>
          <leafValues>0.12544954 -0.19427007</leafValues></_>
        <_>
          <internalNodes>0 -1 611 -0.0011039407</internalNodes>
          <leafValues>-0.14212175 0.21692114</leafValues></_>
        <_>
          <internalNodes>0 -1 909 0.0058004307</internalNodes>
          <leafValues>0.047654796 -0.58165944</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.03970798</internalNodes>
          <leafValues>0.4818344 -0.05973083</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.4321557</internalNodes>
          <leafValues>0.5729744 -0.043301743</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.01091465</internalNodes>
          <leafValues>-0.220344 0.13352811</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.00025412452</internalNodes>
          <leafValues>-0.10220541 0.25696737</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.20607126</internalNodes>
          <leafValues>-0.6394136 0.03979649</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0010911715</internalNodes>
          <leafValues>0.141623 -0.20467171</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.04875171</internalNodes>
          <leafValues>-0.13519165 0.2110569</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.16194905</internalNodes>
          <leafValues>0.4205431 -0.069488</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.4139177</internalNodes>
          <leafValues>0.6001605 -0.043134138</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.0057441383</internalNodes>
          <leafValues>0.06398889 -0.44276106</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.00037634672</internalNodes>
          <leafValues>-0.09452589 0.27511945</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.011793575</internalNodes>
          <leafValues>-0.8505249 0.030763987</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.0029251124</internalNodes>
          <leafValues>-0.61118305 0.027695647</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.03761878</internalNodes>
          <leafValues>-0.1287478 0.17040998</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.14673306</internalNodes>
          <leafValues>-0.07267962 0.36905506</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.04524125</internalNodes>
          <leafValues>0.3949593 -0.054712757</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.03557919</internalNodes>
          <leafValues>-0.124002896 0.23776363</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.5579334</internalNodes>
          <leafValues>0.5939206 -0.03771274</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.025658462</internalNodes>
          <leafValues>0.33751926 -0.0703665</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.00016581455</internalNodes>
          <leafValues>0.22622816 -0.1055219</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0071815257</internalNodes>
          <leafValues>-0.51227325 0.04768264</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.059939597</internalNodes>
          <leafValues>-0.11783958 0.18436097</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.2457552</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 984 -0.022045262</internalNodes>
          <leafValues>0.31736022 -0.30238095</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.058519043</internalNodes>
          <leafValues>0.24870989 -0.23870026</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.006983363</internalNodes>
          <leafValues>0.14724034 -0.32959408</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.01867012</internalNodes>
          <leafValues>-0.06345857 0.54269993</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.0035578974</internalNodes>
          <leafValues>0.16359176 -0.28497097</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 0.00895947</internalNodes>
          <leafValues>-0.17277269 0.22294895</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00084560027</internalNodes>
          <leafValues>0.12548786 -0.24921863</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.016365726</internalNodes>
          <leafValues>-0.117833346 0.32398438</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.004203613</internalNodes>
          <leafValues>-0.12519823 0.3151047</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.0002834703</internalNodes>
          <leafValues>0.3441194 -0.07758459</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.00976596</internalNodes>
          <leafValues>0.35524866 -0.08814533</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.03423311</internalNodes>
          <leafValues>-0.18835805 0.16969785</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.009604547</internalNodes>
          <leafValues>0.06411467 -0.4347207</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.001982234</internalNodes>
          <leafValues>-0.22212444 0.14564048</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.0054234522</internalNodes>
          <leafValues>0.11166782 -0.26708072</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.0002751528</internalNodes>
          <leafValues>-0.09602876 0.31924164</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.011274166</internalNodes>
          <leafValues>0.035717167 -0.8857968</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00041748903</internalNodes>
          <leafValues>-0.098863564 0.29767323</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0061705178</internalNodes>
          <leafValues>-0.51513153 0.05398851</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.00015472014</internalNodes>
          <leafValues>0.17379364 -0.15105423</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.020249315</internalNodes>
          <leafValues>0.23622136 -0.11835965</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.37709165</internalNodes>
          <leafValues>-0.038404316 0.73878753</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.0003845369</internalNodes>
          <leafValues>-0.06707361 0.34817168</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.0014616272</internalNodes>
          <leafValues>0.114742786 -0.24225579</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 0.00037425198</internalNodes>
          <leafValues>-0.09407405 0.26490653</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00815896</internalNodes>
          <leafValues>-0.3084755 0.083093904</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.0069189314</internalNodes>
          <leafValues>-0.34169918 0.06733023</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.022250075</internalNodes>
          <leafValues>0.37322822 -0.071287625</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.11373427</internalNodes>
          <leafValues>0.82169634 -0.032824054</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.018089674</internalNodes>
          <leafValues>-0.1890859 0.13898553</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.0007614441</internalNodes>
          <leafValues>0.15135503 -0.25003174</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.0015428851</internalNodes>
          <leafValues>-0.09344643 0.28739086</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0026521813</internalNodes>
          <leafValues>-0.22288631 0.120049365</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 -0.0033451277</internalNodes>
          <leafValues>-0.207251 0.11871859</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.00030229578</internalNodes>
          <leafValues>-0.0931611 0.25350916</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.011473797</internalNodes>
          <leafValues>-0.62657803 0.043893456</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.2084117</internalNodes>
          <leafValues>0.031469274 -0.60533684</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 -0.0023757992</internalNodes>
          <leafValues>0.3080459 -0.077977814</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0033443351</internalNodes>
          <leafValues>0.04236695 -0.67016494</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.00011735468</internalNodes>
          <leafValues>-0.15314245 0.16393656</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.0074278004</internalNodes>
          <leafValues>-0.08476347 0.27151412</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.53022844</internalNodes>
          <leafValues>0.5841673 -0.033692375</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.006007669</internalNodes>
          <leafValues>0.24078174 -0.08996477</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.0066796103</internalNodes>
          <leafValues>0.062401377 -0.3811409</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.013580529</internalNodes>
          <leafValues>-0.4154969 0.049080137</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.00027455398</internalNodes>
          <leafValues>-0.079571575 0.27306956</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00029192126</internalNodes>
          <leafValues>-0.0727016 0.25914708</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.00813516</internalNodes>
          <leafValues>-0.70957714 0.029574431</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.0063827494</internalNodes>
          <leafValues>0.027511472 -0.56577176</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.026322782</internalNodes>
          <leafValues>0.252362 -0.08626799</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.001260347</internalNodes>
          <leafValues>0.083974265 -0.24312867</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.00056610926</internalNodes>
          <leafValues>-0.11493087 0.18535505</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.0008714658</internalNodes>
          <leafValues>-0.14867128 0.14105898</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>69</maxWeakCount>
      <stageThreshold>-1.2539493</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 179 0.083807155</internalNodes>
          <leafValues>-0.41932842 0.2314225</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.0135828685</internalNodes>
          <leafValues>-0.22522564 0.28008264</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.0035626334</internalNodes>
          <leafValues>0.12526345 -0.34945753</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.028861213</internalNodes>
          <leafValues>-0.23884419 0.16969515</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.01905036</internalNodes>
          <leafValues>-0.463213 0.07545612</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0009011156</internalNodes>
          <leafValues>-0.17550117 0.18695578</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.023331141</internalNodes>
          <leafValues>0.41744787 -0.11261782</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 0.02640767</internalNodes>
          <leafValues>-0.063499674 0.35779157</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.007763689</internalNodes>
          <leafValues>0.04852287 -0.48396364</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.0023387624</internalNodes>
          <leafValues>0.1913909 -0.14238665</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.013228133</internalNodes>
          <leafValues>-0.094796866 0.32695872</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.0010928874</internalNodes>
          <leafValues>0.12608293 -0.19670554</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.07305821</internalNodes>
          <leafValues>-0.09910198 0.28047147</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0009337475</internalNodes>
          <leafValues>0.1229347 -0.23269682</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.1761173</internalNodes>
          <leafValues>-0.07550924 0.5521836</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.008405317</internalNodes>
          <leafValues>0.22565962 -0.100450054</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0006111604</internalNodes>
          <leafValues>-0.0753439 0.3209193</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.0054634036</internalNodes>
          <leafValues>-0.30143476 0.07716552</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.033847205</internalNodes>
          <leafValues>0.23345603 -0.100693285</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.006735192</internalNodes>
          <leafValues>-0.6696327 0.03366214</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.46435657</internalNodes>
          <leafValues>0.8637731 -0.028186176</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.008138737</internalNodes>
          <leafValues>0.037157524 -0.82616985</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 0.00034502556</internalNodes>
          <leafValues>-0.0906033 0.2597574</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.013688245</internalNodes>
          <leafValues>0.048274953 -0.5990986</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.4080479</internalNodes>
          <leafValues>0.6925135 -0.037670508</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.00028488686</internalNodes>
          <leafValues>0.24587253 -0.07708176</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.009895192</internalNodes>
          <leafValues>-0.5237326 0.0346054</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.007698522</internalNodes>
          <leafValues>-0.07039711 0.31312189</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.0038957212</internalNodes>
          <leafValues>-0.5993559 0.03363982</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0014743208</internalNodes>
          <leafValues>0.22785035 -0.093634024</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.0028673038</internalNodes>
          <leafValues>-0.43313578 0.047564868</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.049267843</internalNodes>
          <leafValues>-0.08145807 0.27123925</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.11561215</internalNodes>
          <leafValues>-0.24954475 0.085292235</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.0030712057</internalNodes>
          <leafValues>-0.34880525 0.052885022</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.00056912296</internalNodes>
          <leafValues>0.096291654 -0.20118804</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.01988526</internalNodes>
          <leafValues>0.40799 -0.06226782</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.010731455</internalNodes>
          <leafValues>-0.73924637 0.033443775</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.00043070887</internalNodes>
          <leafValues>0.28408203 -0.07690587</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.010956671</internalNodes>
          <leafValues>0.2094492 -0.08692137</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.03694683</internalNodes>
          <leafValues>-0.08978411 0.2771197</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.007648074</internalNodes>
          <leafValues>-0.46659476 0.040657986</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 7.228149e-05</internalNodes>
          <leafValues>-0.10197664 0.18766648</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.015642833</internalNodes>
          <leafValues>0.03059748 -0.7018439</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 0.00026681265</internalNodes>
          <leafValues>-0.08889897 0.21620427</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 0.0065228986</internalNodes>
          <leafValues>0.047937866 -0.3944544</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.015885266</internalNodes>
          <leafValues>0.21287286 -0.08238537</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.009497361</internalNodes>
          <leafValues>-0.094072714 0.26604676</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0020803087</internalNodes>
          <leafValues>0.0881595 -0.23865445</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.003993624</internalNodes>
          <leafValues>0.05563757 -0.31381688</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.022967622</internalNodes>
          <leafValues>0.35844243 -0.0521282</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 0.016743058</internalNodes>
          <leafValues>-0.056944825 0.3129781</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.008450786</internalNodes>
          <leafValues>-0.08370541 0.22977561</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.2298654</internalNodes>
          <leafValues>0.40198216 -0.04991356</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.0057847453</internalNodes>
          <leafValues>-0.7903875 0.02354716</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0016633184</internalNodes>
          <leafValues>0.05929192 -0.27855116</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.0005007541</internalNodes>
          <leafValues>0.27061138 -0.067009754</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.3548038</internalNodes>
          <leafValues>-0.023255602 0.7718897</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.00063347607</internalNodes>
          <leafValues>0.13194548 -0.16535507</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.007970334</internalNodes>
          <leafValues>0.27739218 -0.070358045</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.047972366</internalNodes>
          <leafValues>-0.10275065 0.18377984</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.033938862</internalNodes>
          <leafValues>0.25285143 -0.098691516</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.114961326</internalNodes>
          <leafValues>-0.022334877 0.68708646</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 7.467807e-05</internalNodes>
          <leafValues>-0.1121825 0.15654737</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.0065882485</internalNodes>
          <leafValues>-0.72948486 0.024928523</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.0033692191</internalNodes>
          <leafValues>0.029426636 -0.5166683</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.00046080851</internalNodes>
          <leafValues>0.26274738 -0.06706905</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.0020787972</internalNodes>
          <leafValues>-0.42923352 0.039597247</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.0006532881</internalNodes>
          <leafValues>-0.11466385 0.14424063</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.003405951</internalNodes>
          <leafValues>0.052321795 -0.35048935</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>59</maxWeakCount>
      <stageThreshold>-1.2030032</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 41 0.29989427</internalNodes>
          <leafValues>-0.29606846 0.423</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.3539767</internalNodes>
          <leafValues>0.41303384 -0.1946803</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.041874375</internalNodes>
          <leafValues>-0.12538837 0.36343318</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.004047836</internalNodes>
          <leafValues>0.120268635 -0.25508204</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.044793475</internalNodes>
          <leafValues>-0.1579867 0.23935805</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.20035976</internalNodes>
          <leafValues>-0.050462216 0.7511798</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.015925035</internalNodes>
          <leafValues>-0.45028645 0.077702016</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.104884386</internalNodes>
          <leafValues>0.40734234 -0.0795004</leafValues></_>
        <_>
          <internalNodes>0 -1 35 0.04345513</internalNodes>
          <leafValues>-0.1330955 0.21552846</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.107320786</internalNodes>
          <leafValues>-0.1150512 0.2559004</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0018321866</internalNodes>
          <leafValues>0.12835711 -0.23345596</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.01467739</internalNodes>
          <leafValues>-0.09045196 0.38309896</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.0106137</internalNodes>
          <leafValues>0.28744462 -0.0631135</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.02895164</internalNodes>
          <leafValues>-0.091236465 0.2616475</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.0022926142</internalNodes>
          <leafValues>-0.44507703 0.045974106</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.0109859705</internalNodes>
          <leafValues>-0.11173131 0.18911117</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.0030443505</internalNodes>
          <leafValues>0.044753425 -0.4389869</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.004018559</internalNodes>
          <leafValues>0.053746473 -0.39432296</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.10122083</internalNodes>
          <leafValues>0.50602275 -0.038338784</leafValues></_>
        <_>
          <internalNodes>0 -1 730 -0.0052058715</internalNodes>
          <leafValues>-0.8076416 0.027789257</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.039077982</internalNodes>
          <leafValues>0.22522157 -0.08702747</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.011794537</internalNodes>
          <leafValues>-0.10365871 0.21503654</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 0.0017256353</internalNodes>
          <leafValues>0.028544765 -0.6888636</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.15729125</internalNodes>
          <leafValues>0.024704628 -0.68753064</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.0102249775</internalNodes>
          <leafValues>0.058799934 -0.30298623</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.0050915806</internalNodes>
          <leafValues>-0.21228643 0.10121119</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.00994847</internalNodes>
          <leafValues>0.15099797 -0.12972455</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.007231175</internalNodes>
          <leafValues>0.020000143 -0.90271956</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.03462875</internalNodes>
          <leafValues>-0.059161372 0.3493378</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.013871921</internalNodes>
          <leafValues>0.21237403 -0.09021184</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.0060347505</internalNodes>
          <leafValues>-0.2317312 0.08087046</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.0034162938</internalNodes>
          <leafValues>0.020389974 -0.8248505</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.0012741756</internalNodes>
          <leafValues>0.111726604 -0.16079156</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.004546487</internalNodes>
          <leafValues>-0.27680576 0.07555079</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.06621362</internalNodes>
          <leafValues>0.36810437 -0.051008094</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.0047469893</internalNodes>
          <leafValues>0.23156175 -0.08510399</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.015517386</internalNodes>
          <leafValues>-0.6158247 0.034586567</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0022044368</internalNodes>
          <leafValues>-0.3409491 0.050802294</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.012371232</internalNodes>
          <leafValues>-0.09163079 0.19808485</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.0021166978</internalNodes>
          <leafValues>0.05260375 -0.34404817</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.012493776</internalNodes>
          <leafValues>0.02146093 -0.7930038</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0026057935</internalNodes>
          <leafValues>0.12616575 -0.15265127</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0058918735</internalNodes>
          <leafValues>-0.5080826 0.04056678</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.005122235</internalNodes>
          <leafValues>-0.7899844 0.020141905</leafValues></_>
        <_>
          <internalNodes>0 -1 766 0.00045285566</internalNodes>
          <leafValues>-0.06962035 0.30311146</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0004254951</internalNodes>
          <leafValues>-0.0767373 0.25800946</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.07008085</internalNodes>
          <leafValues>-0.08576026 0.21637769</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.04130688</internalNodes>
          <leafValues>0.44304088 -0.041808374</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.0061977976</internalNodes>
          <leafValues>-0.09993212 0.16692509</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.575515</internalNodes>
          <leafValues>0.8444719 -0.02187292</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0072223223</internalNodes>
          <leafValues>0.027749978 -0.7910726</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.0074723437</internalNodes>
          <leafValues>0.032951344 -0.4311211</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.005969255</internalNodes>
          <leafValues>0.10093172 -0.17250183</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.07535373</internalNodes>
          <leafValues>0.8595867 -0.020844884</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.006261478</internalNodes>
          <leafValues>-0.43880072 0.045530498</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -1.624619e-05</internalNodes>
          <leafValues>0.16178569 -0.1078741</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -4.316672e-05</internalNodes>
          <leafValues>0.14341927 -0.11737837</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.0039250003</internalNodes>
          <leafValues>0.02725627 -0.6441613</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.004429845</internalNodes>
          <leafValues>-0.621089 0.022025565</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-1.2359743</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 239 0.12825143</internalNodes>
          <leafValues>-0.46181172 0.2234012</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0071566626</internalNodes>
          <leafValues>0.21502897 -0.29013228</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.0032551694</internalNodes>
          <leafValues>0.20654856 -0.21049184</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.010080712</internalNodes>
          <leafValues>0.2814182 -0.110896654</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00566173</internalNodes>
          <leafValues>-0.48387393 0.03913955</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.0050676214</internalNodes>
          <leafValues>-0.15402657 0.1760615</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.00841784</internalNodes>
          <leafValues>-0.5854399 0.008732324</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.012415332</internalNodes>
          <leafValues>-0.08730922 0.3141082</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.009733655</internalNodes>
          <leafValues>0.28900528 -0.100280516</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.0052832505</internalNodes>
          <leafValues>0.06539557 -0.45237684</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.00081761973</internalNodes>
          <leafValues>0.11469022 -0.18977559</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.033086464</internalNodes>
          <leafValues>0.4676767 -0.05535479</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.002930583</internalNodes>
          <leafValues>0.15921666 -0.15882006</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.049892593</internalNodes>
          <leafValues>-0.06695419 0.62533706</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.004523674</internalNodes>
          <leafValues>-0.48818836 0.0623304</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.005953327</internalNodes>
          <leafValues>0.018168764 -0.61073613</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.030040566</internalNodes>
          <leafValues>-0.06252614 0.319794</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.020377448</internalNodes>
          <leafValues>-0.6933527 0.027463395</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.009884061</internalNodes>
          <leafValues>0.2185403 -0.09738117</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.0049643246</internalNodes>
          <leafValues>-0.561194 0.029539198</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.7117996</internalNodes>
          <leafValues>-0.02403746 0.8533741</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.028204763</internalNodes>
          <leafValues>0.27534053 -0.05817571</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.25628954</internalNodes>
          <leafValues>-0.03148214 0.61958474</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.4527459</internalNodes>
          <leafValues>0.5246782 -0.034768745</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.06308016</internalNodes>
          <leafValues>-0.08043843 0.23871607</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.01090009</internalNodes>
          <leafValues>0.12002075 -0.16624641</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.009096414</internalNodes>
          <leafValues>0.24262798 -0.08155168</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.0027949726</internalNodes>
          <leafValues>0.17798238 -0.123287685</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.018683385</internalNodes>
          <leafValues>-0.09180338 0.23091407</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.123372585</internalNodes>
          <leafValues>-0.07312226 0.2815364</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 -0.000365177</internalNodes>
          <leafValues>0.27180317 -0.065006986</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.08966267</internalNodes>
          <leafValues>0.5035929 -0.03616873</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.0053342534</internalNodes>
          <leafValues>0.03244078 -0.60144395</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.0007447429</internalNodes>
          <leafValues>-0.059943754 0.3070731</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.005991988</internalNodes>
          <leafValues>0.05495185 -0.33674562</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.00088305725</internalNodes>
          <leafValues>-0.051077984 0.33816153</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.0035980023</internalNodes>
          <leafValues>-0.51565146 0.04039503</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 -0.002543004</internalNodes>
          <leafValues>-0.37464157 0.043414604</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.00033959205</internalNodes>
          <leafValues>0.2519731 -0.070256464</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.0012609824</internalNodes>
          <leafValues>-0.22872216 0.07268702</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0015351351</internalNodes>
          <leafValues>0.121987246 -0.14750573</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 0.010942782</internalNodes>
          <leafValues>0.04687918 -0.36217794</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 0.0046732128</internalNodes>
          <leafValues>0.04254604 -0.3494828</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.01966868</internalNodes>
          <leafValues>-0.07701368 0.2219775</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.0041752374</internalNodes>
          <leafValues>0.107417524 -0.17717211</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.015634943</internalNodes>
          <leafValues>-0.8777261 0.017631682</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.00041690096</internalNodes>
          <leafValues>-0.071603015 0.2512855</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.008656243</internalNodes>
          <leafValues>-0.19206701 0.09327803</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.011300527</internalNodes>
          <leafValues>-0.062137745 0.37714726</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.010085503</internalNodes>
          <leafValues>0.03042081 -0.685305</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.004592498</internalNodes>
          <leafValues>-0.44406068 0.033346955</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.00406566</internalNodes>
          <leafValues>0.17032063 -0.0949487</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.0095043015</internalNodes>
          <leafValues>0.03351202 -0.5249185</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.43241096</internalNodes>
          <leafValues>0.05152123 -0.29547015</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.002526901</internalNodes>
          <leafValues>-0.21298581 0.080302276</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.019283026</internalNodes>
          <leafValues>0.24413629 -0.07347845</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.00051268295</internalNodes>
          <leafValues>-0.060943812 0.24842124</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.0039302697</internalNodes>
          <leafValues>0.027496401 -0.58966434</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.00032059438</internalNodes>
          <leafValues>-0.0813281 0.19864333</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 0.002144924</internalNodes>
          <leafValues>0.050049473 -0.34778348</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.003215293</internalNodes>
          <leafValues>-0.26528352 0.06470141</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.029864393</internalNodes>
          <leafValues>-0.11259022 0.14326328</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0001299865</internalNodes>
          <leafValues>-0.12077309 0.14012818</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.001727365</internalNodes>
          <leafValues>0.082702726 -0.21812792</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.0004241293</internalNodes>
          <leafValues>-0.06225867 0.2624709</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.0084901415</internalNodes>
          <leafValues>0.023584709 -0.7517005</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0026184935</internalNodes>
          <leafValues>-0.37052813 0.0422938</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.004459412</internalNodes>
          <leafValues>0.05229776 -0.3088716</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.04039289</internalNodes>
          <leafValues>0.01734574 -0.84056073</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.009894895</internalNodes>
          <leafValues>-0.07469551 0.22396256</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.015336353</internalNodes>
          <leafValues>0.2263377 -0.07978788</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0045566764</internalNodes>
          <leafValues>-0.6007949 0.027695773</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.007555262</internalNodes>
          <leafValues>0.021218956 -0.68622</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.0055184737</internalNodes>
          <leafValues>0.02742834 -0.5261739</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0005994627</internalNodes>
          <leafValues>-0.079803266 0.2037086</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.013284505</internalNodes>
          <leafValues>-0.0600635 0.29206094</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>79</maxWeakCount>
      <stageThreshold>-1.1217846</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 161 0.024659395</internalNodes>
          <leafValues>-0.21571572 0.3448078</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.00839846</internalNodes>
          <leafValues>-0.16366962 0.27721843</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.0069505516</internalNodes>
          <leafValues>0.15949543 -0.25686204</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.00056546635</internalNodes>
          <leafValues>0.063246965 -0.32269216</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.00046942456</internalNodes>
          <leafValues>-0.06604571 0.32059073</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.009411747</internalNodes>
          <leafValues>-0.15233245 0.25985366</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.009490931</internalNodes>
          <leafValues>0.3192045 -0.048292145</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.022184571</internalNodes>
          <leafValues>-0.11665209 0.25795376</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.18237844</internalNodes>
          <leafValues>0.10795792 -0.38565427</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.0006137918</internalNodes>
          <leafValues>-0.109169655 0.31495988</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.008384582</internalNodes>
          <leafValues>-0.3880638 0.10588343</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.0039400263</internalNodes>
          <leafValues>0.05712379 -0.2971354</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.00701694</internalNodes>
          <leafValues>-0.14344925 0.13846447</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.013059026</internalNodes>
          <leafValues>-0.1123674 0.17868565</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.01973053</internalNodes>
          <leafValues>-0.075342044 0.30519396</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 2.5045674e-05</internalNodes>
          <leafValues>-0.1310719 0.14395219</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.025078773</internalNodes>
          <leafValues>0.03824967 -0.4710499</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.016535139</internalNodes>
          <leafValues>0.33069223 -0.06448723</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.018148184</internalNodes>
          <leafValues>-0.11741185 0.15298574</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.00621704</internalNodes>
          <leafValues>-0.28609577 0.0641134</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -0.003266681</internalNodes>
          <leafValues>-0.2574064 0.069548786</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.0004971889</internalNodes>
          <leafValues>0.30758703 -0.062998936</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 0.005416451</internalNodes>
          <leafValues>0.05241709 -0.329272</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.0067733796</internalNodes>
          <leafValues>0.19334695 -0.087437555</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.0048592202</internalNodes>
          <leafValues>-0.38002038 0.03945569</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.0006320424</internalNodes>
          <leafValues>-0.05698018 0.30880824</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.17474867</internalNodes>
          <leafValues>-0.016539214 0.73110896</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.011551038</internalNodes>
          <leafValues>0.13188757 -0.11978151</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.007847646</internalNodes>
          <leafValues>-0.5348223 0.032755524</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0.002405384</internalNodes>
          <leafValues>-0.13248639 0.13909672</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.0079964185</internalNodes>
          <leafValues>0.013956571 -0.93984514</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.0001966161</internalNodes>
          <leafValues>-0.12024023 0.13405003</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.00046681362</internalNodes>
          <leafValues>0.30065176 -0.05130195</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 -0.007636669</internalNodes>
          <leafValues>-0.78445035 0.021189956</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.07088876</internalNodes>
          <leafValues>0.7382353 -0.025005268</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.014202388</internalNodes>
          <leafValues>-0.07658369 0.1800814</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.011622317</internalNodes>
          <leafValues>0.22461165 -0.091578476</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.010855176</internalNodes>
          <leafValues>0.05089787 -0.32462102</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.0035795579</internalNodes>
          <leafValues>0.02532909 -0.5802598</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.020923445</internalNodes>
          <leafValues>-0.08232746 0.18746279</leafValues></_>
        <_>
          <internalNodes>0 -1 960 0.0018465098</internalNodes>
          <leafValues>0.03441111 -0.47494844</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.006676731</internalNodes>
          <leafValues>0.018433858 -0.70074195</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.0004528938</internalNodes>
          <leafValues>0.28281775 -0.06003491</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.0003360055</internalNodes>
          <leafValues>-0.0641781 0.2750275</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.0002796749</internalNodes>
          <leafValues>0.12693322 -0.12305798</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.002669584</internalNodes>
          <leafValues>-0.31269357 0.05000649</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.0016979859</internalNodes>
          <leafValues>0.11603486 -0.1340558</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.004675623</internalNodes>
          <leafValues>-0.26860058 0.06731063</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0026798588</internalNodes>
          <leafValues>0.16724499 -0.09803646</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.003424223</internalNodes>
          <leafValues>-0.34716862 0.055525094</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.004671327</internalNodes>
          <leafValues>-0.075904846 0.21699402</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 -0.0004196917</internalNodes>
          <leafValues>0.23155011 -0.06670865</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.6104313</internalNodes>
          <leafValues>-0.020084077 0.738098</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -0.011588819</internalNodes>
          <leafValues>0.072036296 -0.20661747</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.010154998</internalNodes>
          <leafValues>0.2856333 -0.055186655</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0004930344</internalNodes>
          <leafValues>0.27375528 -0.049218904</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 0.04429128</internalNodes>
          <leafValues>0.02074514 -0.7294592</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.0912825</internalNodes>
          <leafValues>-0.29568425 0.043447148</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.16414616</internalNodes>
          <leafValues>0.051594023 -0.32052636</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.08772035</internalNodes>
          <leafValues>0.08190817 -0.18149011</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0021983334</internalNodes>
          <leafValues>-0.18706629 0.084935695</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.0082222</internalNodes>
          <leafValues>0.015579943 -0.9416779</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0056043984</internalNodes>
          <leafValues>-0.19979766 0.06398738</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 0.00027579028</internalNodes>
          <leafValues>-0.068803504 0.2094209</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.0067274775</internalNodes>
          <leafValues>0.018717887 -0.8100969</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.011923533</internalNodes>
          <leafValues>0.028593179 -0.4483445</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 0.0003860223</internalNodes>
          <leafValues>-0.06564651 0.21434088</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.001975236</internalNodes>
          <leafValues>0.098336495 -0.14140517</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.0075008348</internalNodes>
          <leafValues>0.023101393 -0.5283981</leafValues></_>
        <_>
          <internalNodes>0 -1 902 0.007066505</internalNodes>
          <leafValues>-0.084420145 0.17181271</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.0066654873</internalNodes>
          <leafValues>-0.7767612 0.019345386</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.0003591613</internalNodes>
          <leafValues>0.10707051 -0.13421224</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0073132953</internalNodes>
          <leafValues>-0.07539813 0.22195156</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.00431515</internalNodes>
          <leafValues>-0.2664747 0.076640435</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.0030926052</internalNodes>
          <leafValues>-0.11221938 0.13597296</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.0072787954</internalNodes>
          <leafValues>-0.08766914 0.1569211</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.05101406</internalNodes>
          <leafValues>-0.039162762 0.36126184</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.0012789264</internalNodes>
          <leafValues>0.08026121 -0.18328346</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.0044968496</internalNodes>
          <leafValues>-0.07194416 0.1879039</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.1306286</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 302 0.046438478</internalNodes>
          <leafValues>-0.32117602 0.19724771</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.0037639227</internalNodes>
          <leafValues>0.1341666 -0.29250717</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.02470405</internalNodes>
          <leafValues>-0.26286498 0.12392984</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0103827715</internalNodes>
          <leafValues>-0.42222267 0.07962504</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.019164022</internalNodes>
          <leafValues>-0.13277137 0.22086766</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.0026163678</internalNodes>
          <leafValues>-0.108619995 0.26062125</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.2746318</internalNodes>
          <leafValues>-0.04261835 0.6473749</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.0008293025</internalNodes>
          <leafValues>0.05273542 -0.3121516</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.0012058644</internalNodes>
          <leafValues>-0.11134741 0.19989847</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 -0.001803372</internalNodes>
          <leafValues>-0.12934344 0.14824988</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.008070318</internalNodes>
          <leafValues>0.058860254 -0.68812597</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.0009722438</internalNodes>
          <leafValues>-0.05316793 0.40370864</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.117315866</internalNodes>
          <leafValues>0.4331306 -0.03676254</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.03304338</internalNodes>
          <leafValues>-0.096650936 0.17229797</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.0018906598</internalNodes>
          <leafValues>0.11315024 -0.16008455</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.0044204514</internalNodes>
          <leafValues>0.2504047 -0.08629985</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.009645568</internalNodes>
          <leafValues>0.04644606 -0.4984905</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.00061505934</internalNodes>
          <leafValues>0.32971478 -0.05367671</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.0011918929</internalNodes>
          <leafValues>0.10657001 -0.13872616</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.014158077</internalNodes>
          <leafValues>-0.061142784 0.27665398</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.0035617147</internalNodes>
          <leafValues>-0.753837 0.02014879</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.20460615</internalNodes>
          <leafValues>0.31567302 -0.051991623</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.0055322447</internalNodes>
          <leafValues>0.02962577 -0.59823626</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.053451627</internalNodes>
          <leafValues>0.24753468 -0.064597934</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.005648257</internalNodes>
          <leafValues>0.05994492 -0.26363823</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.00030609855</internalNodes>
          <leafValues>-0.07627244 0.19404551</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.012866499</internalNodes>
          <leafValues>-0.69730246 0.021272555</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.0094313435</internalNodes>
          <leafValues>-0.21006593 0.06704274</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.06270617</internalNodes>
          <leafValues>0.79586273 -0.020170297</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 0.0044361744</internalNodes>
          <leafValues>0.031857036 -0.58532244</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.008405249</internalNodes>
          <leafValues>0.03193763 -0.40630457</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.01352112</internalNodes>
          <leafValues>-0.0889944 0.1707414</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.01812602</internalNodes>
          <leafValues>0.03770027 -0.38927436</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.00035509147</internalNodes>
          <leafValues>0.24293765 -0.06540747</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.00037682016</internalNodes>
          <leafValues>0.25379094 -0.05823817</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.027325146</internalNodes>
          <leafValues>0.040422786 -0.4123302</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.21291961</internalNodes>
          <leafValues>-0.05724598 0.29143724</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.012238419</internalNodes>
          <leafValues>-0.082365036 0.18331823</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.0017233797</internalNodes>
          <leafValues>-0.22317098 0.06669638</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0007039057</internalNodes>
          <leafValues>-0.13767053 0.11466374</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.024997957</internalNodes>
          <leafValues>0.45214579 -0.03604236</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.015999319</internalNodes>
          <leafValues>0.102400735 -0.15594171</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.0031683177</internalNodes>
          <leafValues>-0.34847003 0.04329059</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.08524498</internalNodes>
          <leafValues>0.36966398 -0.03934178</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.007597552</internalNodes>
          <leafValues>0.032750353 -0.49265975</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.002816678</internalNodes>
          <leafValues>-0.34528235 0.037273128</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.0004966804</internalNodes>
          <leafValues>0.2988567 -0.053937722</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -3.4130506e-05</internalNodes>
          <leafValues>0.15547234 -0.09093073</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.08030345</internalNodes>
          <leafValues>-0.028240971 0.5153297</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.0044658026</internalNodes>
          <leafValues>-0.45642215 0.035607584</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.009817818</internalNodes>
          <leafValues>-0.10443245 0.15884146</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.21945144</internalNodes>
          <leafValues>-0.020109357 0.7894395</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00048877415</internalNodes>
          <leafValues>0.25189018 -0.053038955</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.014780609</internalNodes>
          <leafValues>0.024711506 -0.6176883</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.42304277</internalNodes>
          <leafValues>-0.02325019 0.66253024</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.061339136</internalNodes>
          <leafValues>0.05108013 -0.32567722</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0040107374</internalNodes>
          <leafValues>-0.25852138 0.057015702</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.0045535215</internalNodes>
          <leafValues>0.024793183 -0.5363119</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.000627198</internalNodes>
          <leafValues>-0.04358273 0.3387548</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0037362354</internalNodes>
          <leafValues>0.03011091 -0.48298228</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.013236385</internalNodes>
          <leafValues>0.01622462 -0.6924979</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.19824307</internalNodes>
          <leafValues>0.5490573 -0.027554296</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.0056127934</internalNodes>
          <leafValues>-0.33233976 0.050299786</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.002948503</internalNodes>
          <leafValues>-0.22920667 0.05778776</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.012294251</internalNodes>
          <leafValues>0.2843723 -0.057269562</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.010252567</internalNodes>
          <leafValues>0.10591011 -0.16261566</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0076481174</internalNodes>
          <leafValues>-0.6244959 0.018208517</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.00034802267</internalNodes>
          <leafValues>0.20341757 -0.0672961</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 -0.0005662845</internalNodes>
          <leafValues>0.16482592 -0.07883957</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.00268486</internalNodes>
          <leafValues>-0.11956349 0.10768953</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.0031667412</internalNodes>
          <leafValues>0.24303687 -0.06664165</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.0023430544</internalNodes>
          <leafValues>-0.2610125 0.05088078</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.0042456705</internalNodes>
          <leafValues>0.19448775 -0.06794166</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.1465973</internalNodes>
          <leafValues>0.05107261 -0.27436662</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0069365893</internalNodes>
          <leafValues>-0.31799865 0.042332422</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.118305534</internalNodes>
          <leafValues>0.62105113 -0.02216146</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.0043824934</internalNodes>
          <leafValues>-0.6398362 0.023675863</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.0042895824</internalNodes>
          <leafValues>-0.12529895 0.10079624</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.0005931513</internalNodes>
          <leafValues>0.24132438 -0.05430177</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.079341486</internalNodes>
          <leafValues>-0.023248024 0.49514621</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.30175617</internalNodes>
          <leafValues>-0.01934816 0.6036568</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.012721906</internalNodes>
          <leafValues>0.10121476 -0.13126513</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.045728035</internalNodes>
          <leafValues>0.3906462 -0.036034517</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.10476037</internalNodes>
          <leafValues>-0.28863096 0.053303204</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.010432279</internalNodes>
          <leafValues>-0.053531665 0.2574554</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.006656518</internalNodes>
          <leafValues>0.17582849 -0.07451965</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.008802144</internalNodes>
          <leafValues>-0.75262 0.014960041</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.00074815645</internalNodes>
          <leafValues>-0.089044034 0.14069065</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.006481064</internalNodes>
          <leafValues>0.027162336 -0.51615745</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.017186271</internalNodes>
          <leafValues>-0.063710354 0.22548288</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.02288712</internalNodes>
          <leafValues>0.02361394 -0.6289314</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 0.00037739094</internalNodes>
          <leafValues>-0.061217576 0.22300103</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.006249805</internalNodes>
          <leafValues>0.15105869 -0.085695386</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.019311488</internalNodes>
          <leafValues>0.2925811 -0.053054105</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.07575266</internalNodes>
          <leafValues>-0.5506991 0.030452589</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.073968545</internalNodes>
          <leafValues>0.6981719 -0.021942867</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.0051315064</internalNodes>
          <leafValues>0.047284335 -0.32224634</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.21820211</internalNodes>
          <leafValues>0.68975145 -0.027999777</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.032126978</internalNodes>
          <leafValues>0.08175793 -0.16357614</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1940238</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 233 0.32721487</internalNodes>
          <leafValues>-0.24845633 0.24978614</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0013802631</internalNodes>
          <leafValues>0.11920473 -0.25201836</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.025513452</internalNodes>
          <leafValues>-0.4957056 0.057729017</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0072416966</internalNodes>
          <leafValues>-0.1539475 0.1688764</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0011590297</internalNodes>
          <leafValues>0.17220381 -0.13561906</leafValues></_>
        <_>
          <internalNodes>0 -1 781 0.012572309</internalNodes>
          <leafValues>-0.13603139 0.2061782</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 0.15373613</internalNodes>
          <leafValues>0.105220094 -0.58587813</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.00026363737</internalNodes>
          <leafValues>-0.16242029 0.14345297</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.0008809366</internalNodes>
          <leafValues>0.111336395 -0.21887296</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.0077200485</internalNodes>
          <leafValues>-0.3003232 0.07590143</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0017002688</internalNodes>
          <leafValues>0.08123104 -0.19342667</leafValues></_>
        <_>
          <internalNodes>0 -1 855 0.01355211</internalNodes>
          <leafValues>-0.11429157 0.18029752</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.0317906</internalNodes>
          <leafValues>-0.13444589 0.13438824</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.0025554816</internalNodes>
          <leafValues>0.12661698 -0.1493394</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0006634783</internalNodes>
          <leafValues>0.35660297 -0.053516638</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.036345985</internalNodes>
          <leafValues>-0.32065514 0.059639595</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.0001765531</internalNodes>
          <leafValues>-0.115131274 0.12747714</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.0047316095</internalNodes>
          <leafValues>0.02358845 -0.6309931</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.004999317</internalNodes>
          <leafValues>-0.0740725 0.20622706</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.007389376</internalNodes>
          <leafValues>-0.4916595 0.027681692</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.0047848094</internalNodes>
          <leafValues>-0.47444117 0.0306205</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.00054077106</internalNodes>
          <leafValues>-0.060440347 0.23905231</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0002625705</internalNodes>
          <leafValues>0.12762678 -0.10541611</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.46839535</internalNodes>
          <leafValues>0.8422138 -0.01500609</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.38452986</internalNodes>
          <leafValues>-0.020030543 0.61688197</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.03291635</internalNodes>
          <leafValues>-0.047708303 0.2943834</leafValues></_>
        <_>
          <internalNodes>0 -1 675 0.093701124</internalNodes>
          <leafValues>-0.09410486 0.18597928</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.013872783</internalNodes>
          <leafValues>0.17526317 -0.09189773</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.005226754</internalNodes>
          <leafValues>0.011124241 -0.8147601</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.24046881</internalNodes>
          <leafValues>0.36702868 -0.04303618</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.029353594</internalNodes>
          <leafValues>-0.28606573 0.051466018</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.019837927</internalNodes>
          <leafValues>-0.9012831 0.0139877405</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.5430254</internalNodes>
          <leafValues>0.7871465 -0.021217825</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.011517545</internalNodes>
          <leafValues>-0.052955545 0.24573441</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0069862343</internalNodes>
          <leafValues>0.19895872 -0.09674265</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.0044741533</internalNodes>
          <leafValues>0.03100743 -0.47014418</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.0028536501</internalNodes>
          <leafValues>0.2615006 -0.05727901</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.042566195</internalNodes>
          <leafValues>-0.05964117 0.21505338</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.0009799055</internalNodes>
          <leafValues>0.09015684 -0.19902542</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.009221192</internalNodes>
          <leafValues>-0.29028615 0.059258133</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.0004078341</internalNodes>
          <leafValues>0.21350555 -0.06940473</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.03448677</internalNodes>
          <leafValues>-0.03265602 0.4135899</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0054802597</internalNodes>
          <leafValues>-0.41897827 0.031784687</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0005591798</internalNodes>
          <leafValues>-0.05537365 0.24581924</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.007255627</internalNodes>
          <leafValues>0.023405235 -0.5548838</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.012035937</internalNodes>
          <leafValues>-0.14356424 0.08932127</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.09088162</internalNodes>
          <leafValues>0.8084222 -0.018048761</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.011437334</internalNodes>
          <leafValues>-0.37516898 0.041095577</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.0064891567</internalNodes>
          <leafValues>0.01158655 -0.7828432</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 0.00047203613</internalNodes>
          <leafValues>-0.05539807 0.22870974</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.008401481</internalNodes>
          <leafValues>0.016240165 -0.76479024</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0033478276</internalNodes>
          <leafValues>-0.65431964 0.015662948</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.000651227</internalNodes>
          <leafValues>-0.052123796 0.26233876</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 -0.00193354</internalNodes>
          <leafValues>-0.21589935 0.059886515</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 -0.00038320114</internalNodes>
          <leafValues>0.25144523 -0.06531177</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.0053538484</internalNodes>
          <leafValues>0.02778255 -0.52114165</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.0053221527</internalNodes>
          <leafValues>-0.41215372 0.0289409</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.0035138282</internalNodes>
          <leafValues>0.027050933 -0.4642904</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 0.00043744082</internalNodes>
          <leafValues>-0.053667534 0.24738893</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.027304132</internalNodes>
          <leafValues>0.41542244 -0.029621042</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.011779064</internalNodes>
          <leafValues>-0.12605774 0.1115241</leafValues></_>
        <_>
          <internalNodes>0 -1 607 0.0040794183</internalNodes>
          <leafValues>0.019810649 -0.5629188</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.00052703486</internalNodes>
          <leafValues>-0.05192755 0.24731995</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.008213036</internalNodes>
          <leafValues>0.033473406 -0.38179404</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.018886961</internalNodes>
          <leafValues>-0.7324384 0.015988784</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.00807929</internalNodes>
          <leafValues>0.17875087 -0.07033409</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.018187776</internalNodes>
          <leafValues>-0.06496372 0.20165105</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.0042994004</internalNodes>
          <leafValues>0.06547592 -0.23036753</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00049739354</internalNodes>
          <leafValues>-0.0512902 0.2619609</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.0014061008</internalNodes>
          <leafValues>-0.5147023 0.027063092</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.01721262</internalNodes>
          <leafValues>0.15911353 -0.07748356</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0036811759</internalNodes>
          <leafValues>-0.06938123 0.19188723</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.008218763</internalNodes>
          <leafValues>0.114886306 -0.12960744</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.023015328</internalNodes>
          <leafValues>-0.28090057 0.045421228</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.18136466</internalNodes>
          <leafValues>-0.5428587 0.02092381</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.005118635</internalNodes>
          <leafValues>-0.5927092 0.019479556</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 0.0042359466</internalNodes>
          <leafValues>0.028674554 -0.40849853</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.00042816688</internalNodes>
          <leafValues>0.23620282 -0.057890385</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 -0.0010736629</internalNodes>
          <leafValues>-0.116218865 0.110537834</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.045890737</internalNodes>
          <leafValues>-0.119828336 0.11451577</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.014274723</internalNodes>
          <leafValues>0.020505596 -0.6017656</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 -0.00051194115</internalNodes>
          <leafValues>0.22746208 -0.057120845</leafValues></_>
        <_>
          <internalNodes>0 -1 958 0.0036066142</internalNodes>
          <leafValues>0.025251364 -0.56173867</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0034651577</internalNodes>
          <leafValues>-0.37340444 0.031441577</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 7.413988e-05</internalNodes>
          <leafValues>-0.08524949 0.14763021</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.005156911</internalNodes>
          <leafValues>0.01789621 -0.79538053</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.00049699144</internalNodes>
          <leafValues>0.1916463 -0.065465756</leafValues></_>
        <_>
          <internalNodes>0 -1 66 5.8865662e-05</internalNodes>
          <leafValues>0.12087167 -0.10469064</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.0027322555</internalNodes>
          <leafValues>-0.38955846 0.032763164</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0026851906</internalNodes>
          <leafValues>-0.6566723 0.014540912</leafValues></_>
        <_>
          <internalNodes>0 -1 995 0.00046285123</internalNodes>
          <leafValues>-0.054312777 0.24460503</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.007640539</internalNodes>
          <leafValues>-0.08710366 0.13889018</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.0027340655</internalNodes>
          <leafValues>0.06932131 -0.18807374</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.010257857</internalNodes>
          <leafValues>-0.064209096 0.19876115</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.0058650877</internalNodes>
          <leafValues>-0.09533088 0.13039905</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.00040000543</internalNodes>
          <leafValues>-0.16552034 0.08626518</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.0588089</internalNodes>
          <leafValues>-0.021919047 0.651693</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.00057523744</internalNodes>
          <leafValues>0.30890915 -0.036964566</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.000424878</internalNodes>
          <leafValues>-0.049407057 0.28766346</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.005581602</internalNodes>
          <leafValues>0.022230329 -0.6076693</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0847603</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 458 0.09087233</internalNodes>
          <leafValues>-0.24102871 0.2275574</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.01204066</internalNodes>
          <leafValues>0.1258053 -0.3001848</leafValues></_>
        <_>
          <internalNodes>0 -1 898 0.02208482</internalNodes>
          <leafValues>-0.11431042 0.20506038</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.004836734</internalNodes>
          <leafValues>0.111523576 -0.34873047</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.013165049</internalNodes>
          <leafValues>0.13725534 -0.1846683</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.004376067</internalNodes>
          <leafValues>-0.12917781 0.13709272</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0011653937</internalNodes>
          <leafValues>0.11292037 -0.18187006</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.013893752</internalNodes>
          <leafValues>0.2524549 -0.07179028</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.06003151</internalNodes>
          <leafValues>0.34259385 -0.036120996</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.019801125</internalNodes>
          <leafValues>-0.07297069 0.29774693</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0070576696</internalNodes>
          <leafValues>-0.46898174 0.013870722</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0052972427</internalNodes>
          <leafValues>0.065876134 -0.27011955</leafValues></_>
        <_>
          <internalNodes>0 -1 965 0.013494445</internalNodes>
          <leafValues>-0.11018982 0.17934087</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.0004299128</internalNodes>
          <leafValues>-0.064814836 0.23091042</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.02857631</internalNodes>
          <leafValues>0.24315788 -0.056083668</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.42089272</internalNodes>
          <leafValues>-0.019024488 0.8155648</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.0007935177</internalNodes>
          <leafValues>-0.1558303 0.102239855</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.00052861683</internalNodes>
          <leafValues>0.3000553 -0.04481047</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.0028029804</internalNodes>
          <leafValues>0.028103331 -0.47292173</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.0040704785</internalNodes>
          <leafValues>0.043419957 -0.33044904</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.0055623213</internalNodes>
          <leafValues>0.024310686 -0.5404517</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.576698</internalNodes>
          <leafValues>0.4070521 -0.040697813</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.00046527348</internalNodes>
          <leafValues>0.25948632 -0.05642009</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.005799886</internalNodes>
          <leafValues>0.02582704 -0.50293285</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.008997727</internalNodes>
          <leafValues>0.03948247 -0.32643056</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.00039340474</internalNodes>
          <leafValues>0.16656357 -0.08400292</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.009497107</internalNodes>
          <leafValues>0.16028787 -0.08960141</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.011546614</internalNodes>
          <leafValues>0.21906006 -0.065337755</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.029793752</internalNodes>
          <leafValues>-0.099590294 0.17126293</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 3.6131372e-05</internalNodes>
          <leafValues>-0.09665648 0.1331065</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.002514312</internalNodes>
          <leafValues>-0.32601938 0.042104688</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 0.016405765</internalNodes>
          <leafValues>-0.052819867 0.284434</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0076014455</internalNodes>
          <leafValues>-0.64127904 0.024010086</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.000698044</internalNodes>
          <leafValues>-0.049972776 0.29332086</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.0064383587</internalNodes>
          <leafValues>0.023370188 -0.6505417</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.020363757</internalNodes>
          <leafValues>0.21742888 -0.063302256</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.14088793</internalNodes>
          <leafValues>0.936337 -0.011834707</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.011242051</internalNodes>
          <leafValues>-0.6455281 0.025721436</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.004816054</internalNodes>
          <leafValues>0.10173809 -0.12009881</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.025311226</internalNodes>
          <leafValues>-0.051381677 0.3071892</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.022274574</internalNodes>
          <leafValues>0.03345723 -0.4646547</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00036487693</internalNodes>
          <leafValues>-0.065494396 0.19092068</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0037888915</internalNodes>
          <leafValues>0.027680213 -0.44264868</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.04710675</internalNodes>
          <leafValues>0.015413475 -0.82759535</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.046734564</internalNodes>
          <leafValues>0.024596622 -0.43932185</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.00036962616</internalNodes>
          <leafValues>0.20687015 -0.058749724</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.003506733</internalNodes>
          <leafValues>-0.43037018 0.029273285</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.009296406</internalNodes>
          <leafValues>0.01811114 -0.64050376</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.61225677</internalNodes>
          <leafValues>-0.48078743 0.021297326</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.007579423</internalNodes>
          <leafValues>-0.61126196 0.016715853</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.0006272398</internalNodes>
          <leafValues>0.2670097 -0.048541855</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.0085325735</internalNodes>
          <leafValues>0.022470692 -0.5620048</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.002428263</internalNodes>
          <leafValues>0.044717878 -0.24930829</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.17070353</internalNodes>
          <leafValues>-0.01830714 0.70031893</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.000519224</internalNodes>
          <leafValues>0.28622273 -0.036765464</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.008365848</internalNodes>
          <leafValues>0.0151411295 -0.76974416</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.0024616467</internalNodes>
          <leafValues>0.058293328 -0.19330145</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.007329219</internalNodes>
          <leafValues>-0.22852713 0.052186236</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.00040367898</internalNodes>
          <leafValues>-0.056936346 0.2202768</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.0040488644</internalNodes>
          <leafValues>0.038118254 -0.34942645</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.013006909</internalNodes>
          <leafValues>0.010528532 -0.95338076</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.0017848461</internalNodes>
          <leafValues>0.10760771 -0.107967004</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.0056626555</internalNodes>
          <leafValues>0.018223533 -0.6698708</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.0013525955</internalNodes>
          <leafValues>0.07136678 -0.16544385</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.002592205</internalNodes>
          <leafValues>-0.061378926 0.2087862</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.0085639</internalNodes>
          <leafValues>-0.22138096 0.054199114</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.0003225078</internalNodes>
          <leafValues>-0.06554556 0.19788297</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0043861372</internalNodes>
          <leafValues>-0.29192087 0.0440349</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.0039367247</internalNodes>
          <leafValues>-0.025771832 0.5246574</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.002080668</internalNodes>
          <leafValues>-0.9025339 0.016716182</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.0003977082</internalNodes>
          <leafValues>-0.062701434 0.19778591</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.002550282</internalNodes>
          <leafValues>-0.2710248 0.04540164</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.59434825</internalNodes>
          <leafValues>-0.014974044 0.85505664</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.00021715289</internalNodes>
          <leafValues>-0.05876508 0.19033852</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.017060079</internalNodes>
          <leafValues>-0.05085553 0.22333737</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.006602429</internalNodes>
          <leafValues>0.17521739 -0.080356844</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.002328212</internalNodes>
          <leafValues>0.10333226 -0.1276622</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.0026571811</internalNodes>
          <leafValues>-0.29813442 0.04196708</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.013989113</internalNodes>
          <leafValues>-1. 0.010626443</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.023516368</internalNodes>
          <leafValues>0.35760963 -0.03528972</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.0002626243</internalNodes>
          <leafValues>0.10919408 -0.10200265</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.00048407735</internalNodes>
          <leafValues>0.22219092 -0.052566648</leafValues></_>
        <_>
          <internalNodes>0 -1 36 8.1604754e-05</internalNodes>
          <leafValues>0.10066567 -0.11644129</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0042429445</internalNodes>
          <leafValues>0.021392282 -0.5122322</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.023341369</internalNodes>
          <leafValues>0.22880954 -0.050608244</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00093710044</internalNodes>
          <leafValues>-0.044205282 0.26413667</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.064213365</internalNodes>
          <leafValues>-0.27779412 0.04850029</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.005345321</internalNodes>
          <leafValues>0.035903376 -0.31190458</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.06932402</internalNodes>
          <leafValues>0.4610052 -0.026921839</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.0052944752</internalNodes>
          <leafValues>0.019545496 -0.64506227</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.0003749181</internalNodes>
          <leafValues>-0.057486795 0.20687208</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.0061566173</internalNodes>
          <leafValues>0.017127171 -0.64115226</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.00082107657</internalNodes>
          <leafValues>-0.13200447 0.08483436</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.002737014</internalNodes>
          <leafValues>0.23098668 -0.05136286</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.008988617</internalNodes>
          <leafValues>0.01802576 -0.74387884</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.012458399</internalNodes>
          <leafValues>-0.07795335 0.17158885</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.03440682</internalNodes>
          <leafValues>-0.14370546 0.08850296</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.006349321</internalNodes>
          <leafValues>0.21545497 -0.0644125</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.08116242</internalNodes>
          <leafValues>-0.24929632 0.055530604</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.0036789058</internalNodes>
          <leafValues>0.021291755 -0.5068627</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0925707</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 338 0.07129995</internalNodes>
          <leafValues>-0.2889706 0.17389864</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.012240707</internalNodes>
          <leafValues>-0.1640188 0.20974389</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.010016976</internalNodes>
          <leafValues>0.105676726 -0.2597888</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.003458377</internalNodes>
          <leafValues>-0.18662013 0.17395847</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.0046896534</internalNodes>
          <leafValues>-0.2959384 0.04073782</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.008201338</internalNodes>
          <leafValues>0.1218875 -0.16431007</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.028172059</internalNodes>
          <leafValues>0.22528669 -0.12788936</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.017700944</internalNodes>
          <leafValues>-0.016281148 0.32255775</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.019065488</internalNodes>
          <leafValues>-0.08109593 0.2795519</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0019655982</internalNodes>
          <leafValues>0.13319962 -0.14180134</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.019042233</internalNodes>
          <leafValues>0.18595077 -0.09927402</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0034417834</internalNodes>
          <leafValues>-0.3749619 0.054899316</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.00032335066</internalNodes>
          <leafValues>0.24777137 -0.06825306</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.0023124928</internalNodes>
          <leafValues>-0.17532426 0.080085106</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.001632537</internalNodes>
          <leafValues>0.1311573 -0.13400048</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.0068705836</internalNodes>
          <leafValues>-0.41838196 0.03146117</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.009659844</internalNodes>
          <leafValues>-0.03911227 0.4614164</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.0005010267</internalNodes>
          <leafValues>-0.0546029 0.25478655</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.07652082</internalNodes>
          <leafValues>0.045871943 -0.32707992</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.12936842</internalNodes>
          <leafValues>-0.26898244 0.04811228</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.005324386</internalNodes>
          <leafValues>-0.47891158 0.022964228</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.0006766821</internalNodes>
          <leafValues>-0.04019526 0.33760533</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 0.0033681523</internalNodes>
          <leafValues>0.036350813 -0.39577267</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.00031879582</internalNodes>
          <leafValues>-0.06640474 0.20648268</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.022455895</internalNodes>
          <leafValues>-0.039702725 0.35240462</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.009259891</internalNodes>
          <leafValues>0.15668108 -0.09452464</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 0.0063223336</internalNodes>
          <leafValues>0.053992312 -0.28269696</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.043806925</internalNodes>
          <leafValues>0.2402081 -0.053687103</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.2502548</internalNodes>
          <leafValues>0.38439944 -0.034014747</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.0056436546</internalNodes>
          <leafValues>0.054999694 -0.29995003</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.00024636753</internalNodes>
          <leafValues>0.1822582 -0.07540448</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.004021328</internalNodes>
          <leafValues>-0.73096865 0.017095232</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.0032333904</internalNodes>
          <leafValues>-0.075266615 0.19003914</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.0034938871</internalNodes>
          <leafValues>-0.3776153 0.034491036</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.10986504</internalNodes>
          <leafValues>-0.014642385 0.9144703</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.006660278</internalNodes>
          <leafValues>0.018124001 -0.89049286</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.00016281346</internalNodes>
          <leafValues>-0.07570295 0.15955162</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.008484026</internalNodes>
          <leafValues>0.025211267 -0.4759465</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 -0.00041355117</internalNodes>
          <leafValues>0.21425799 -0.059888784</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.019469</internalNodes>
          <leafValues>-0.06534248 0.20899259</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.0028774163</internalNodes>
          <leafValues>-0.46974897 0.025003465</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.05956798</internalNodes>
          <leafValues>0.7851573 -0.017290609</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0033803063</internalNodes>
          <leafValues>-0.7453877 0.022592552</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.00039286434</internalNodes>
          <leafValues>-0.13459128 0.08386952</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00027468195</internalNodes>
          <leafValues>-0.05558499 0.20427449</leafValues></_>
        <_>
          <internalNodes>0 -1 858 0.0033011986</internalNodes>
          <leafValues>0.027360372 -0.39932823</leafValues></_>
        <_>
          <internalNodes>0 -1 373 1.0299863e-05</internalNodes>
          <leafValues>-0.090470575 0.13144022</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.010974715</internalNodes>
          <leafValues>0.014418195 -0.84566104</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.014234338</internalNodes>
          <leafValues>-0.28841498 0.037979394</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0005346335</internalNodes>
          <leafValues>0.09459525 -0.14029686</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.0057804137</internalNodes>
          <leafValues>0.26720867 -0.046120074</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.0017217465</internalNodes>
          <leafValues>-0.14961225 0.09606556</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.0040208893</internalNodes>
          <leafValues>-0.15238573 0.07822895</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.010229287</internalNodes>
          <leafValues>-0.062142164 0.20889823</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.08049576</internalNodes>
          <leafValues>-0.024632385 0.52494603</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.004175181</internalNodes>
          <leafValues>0.041053962 -0.32192528</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.16075924</internalNodes>
          <leafValues>0.3624042 -0.03473153</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.00051370915</internalNodes>
          <leafValues>0.15246597 -0.08883282</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.04339403</internalNodes>
          <leafValues>0.2580428 -0.05237078</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.061156813</internalNodes>
          <leafValues>0.055952203 -0.2448762</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.36051518</internalNodes>
          <leafValues>-0.016910564 0.8163784</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.008268455</internalNodes>
          <leafValues>-0.69919205 0.022012264</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.017308157</internalNodes>
          <leafValues>0.17730336 -0.06489068</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0076989597</internalNodes>
          <leafValues>-0.58759665 0.020302312</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.0069095483</internalNodes>
          <leafValues>-0.69479877 0.013539807</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.0025699404</internalNodes>
          <leafValues>-0.44728974 0.02211308</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.00033978943</internalNodes>
          <leafValues>0.21834376 -0.055849</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.013564527</internalNodes>
          <leafValues>0.2222239 -0.05485695</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.004668439</internalNodes>
          <leafValues>-0.3446371 0.038560715</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0013736812</internalNodes>
          <leafValues>0.07607473 -0.16110659</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.025611</internalNodes>
          <leafValues>-0.04371803 0.2807128</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.00037863152</internalNodes>
          <leafValues>0.19481173 -0.062141288</leafValues></_>
        <_>
          <internalNodes>0 -1 829 0.00399692</internalNodes>
          <leafValues>0.027394816 -0.47883007</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.016676104</internalNodes>
          <leafValues>0.010803873 -0.83530796</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.0035445723</internalNodes>
          <leafValues>0.09226915 -0.11940296</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.41821793</internalNodes>
          <leafValues>0.023716133 -0.49202117</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.012889013</internalNodes>
          <leafValues>-0.21563022 0.053242765</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.00047447745</internalNodes>
          <leafValues>-0.047579467 0.24630724</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.019117784</internalNodes>
          <leafValues>0.22690451 -0.05052694</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.001973674</internalNodes>
          <leafValues>-0.29872376 0.043306172</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.018493894</internalNodes>
          <leafValues>0.15007026 -0.07611527</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0060896077</internalNodes>
          <leafValues>-0.72692275 0.016661525</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.00500793</internalNodes>
          <leafValues>0.25356674 -0.04837003</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0035643876</internalNodes>
          <leafValues>0.03677887 -0.30880997</leafValues></_>
        <_>
          <internalNodes>0 -1 867 0.047171697</internalNodes>
          <leafValues>0.013741227 -0.6593279</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.004402684</internalNodes>
          <leafValues>0.025349211 -0.39043167</leafValues></_>
        <_>
          <internalNodes>0 -1 845 0.00045802264</internalNodes>
          <leafValues>-0.050128154 0.2425635</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.0023210929</internalNodes>
          <leafValues>0.039478377 -0.31227297</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.023397043</internalNodes>
          <leafValues>0.2353569 -0.05059967</leafValues></_>
        <_>
          <internalNodes>0 -1 261 0.0012784398</internalNodes>
          <leafValues>-0.13159445 0.085279085</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.35485426</internalNodes>
          <leafValues>-0.018693656 0.704236</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.00037587463</internalNodes>
          <leafValues>0.09715072 -0.14527015</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.00454459</internalNodes>
          <leafValues>-0.08418729 0.16026658</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0005403028</internalNodes>
          <leafValues>0.25878304 -0.05554496</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.006910398</internalNodes>
          <leafValues>0.025988823 -0.5261234</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.044446148</internalNodes>
          <leafValues>0.64671546 -0.022230158</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.00072932104</internalNodes>
          <leafValues>0.29950696 -0.039252702</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.3827713</internalNodes>
          <leafValues>0.62742466 -0.01887632</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.05058971</internalNodes>
          <leafValues>-0.43088096 0.032366745</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.004156423</internalNodes>
          <leafValues>0.017954169 -0.5553934</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.144218</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 981 -0.010174349</internalNodes>
          <leafValues>0.18824893 -0.23730965</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.029077686</internalNodes>
          <leafValues>0.14442565 -0.2088186</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.0023632501</internalNodes>
          <leafValues>0.182207 -0.15071757</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.005610766</internalNodes>
          <leafValues>-0.2465918 0.12496664</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.019417271</internalNodes>
          <leafValues>0.16191806 -0.13242356</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.17283563</internalNodes>
          <leafValues>-0.05011496 0.54550475</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.012967462</internalNodes>
          <leafValues>0.28710666 -0.061727166</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.0035249353</internalNodes>
          <leafValues>0.121705644 -0.16081926</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.18747658</internalNodes>
          <leafValues>-0.0646875 0.4219254</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.01939398</internalNodes>
          <leafValues>-0.15234585 0.10804749</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.012424604</internalNodes>
          <leafValues>-0.025993004 0.39362445</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.018320702</internalNodes>
          <leafValues>-0.072170205 0.21469404</leafValues></_>
        <_>
          <internalNodes>0 -1 913 0.010552037</internalNodes>
          <leafValues>-0.08723866 0.1781141</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.013304999</internalNodes>
          <leafValues>-0.10377232 0.14409482</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.0026180875</internalNodes>
          <leafValues>0.039037712 -0.38904473</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.21620591</internalNodes>
          <leafValues>0.7765585 -0.030337743</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.00042268436</internalNodes>
          <leafValues>0.25324687 -0.042671025</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.0010850241</internalNodes>
          <leafValues>0.0656965 -0.23333539</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0021877333</internalNodes>
          <leafValues>-0.37034225 0.028602472</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.007204379</internalNodes>
          <leafValues>0.009039467 -0.8036377</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 0.00036761718</internalNodes>
          <leafValues>-0.059067972 0.21662529</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.0027718404</internalNodes>
          <leafValues>-0.34362987 0.046000917</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.008454416</internalNodes>
          <leafValues>-0.18257493 0.066750266</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.002942786</internalNodes>
          <leafValues>-0.47585812 0.025341695</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.00050398184</internalNodes>
          <leafValues>-0.052566383 0.26239848</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.0048578843</internalNodes>
          <leafValues>-0.3127537 0.04938793</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.023344228</internalNodes>
          <leafValues>0.24804327 -0.05359333</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.0066175144</internalNodes>
          <leafValues>0.019656824 -0.5885915</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.018263716</internalNodes>
          <leafValues>-0.06388986 0.19240648</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.0019113659</internalNodes>
          <leafValues>0.092120975 -0.13886677</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.01792044</internalNodes>
          <leafValues>0.01763228 -0.8183673</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.00035057272</internalNodes>
          <leafValues>0.20953296 -0.06076797</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.0025263033</internalNodes>
          <leafValues>-0.33174437 0.039255384</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.013991008</internalNodes>
          <leafValues>0.022910934 -0.47323883</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.0050221467</internalNodes>
          <leafValues>-0.30844417 0.035317227</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.41736132</internalNodes>
          <leafValues>-0.4394318 0.026851548</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -9.5125e-05</internalNodes>
          <leafValues>0.077453226 -0.15572403</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.00041227118</internalNodes>
          <leafValues>-0.057168454 0.24624214</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 0.009329896</internalNodes>
          <leafValues>0.025680864 -0.5174495</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.0040852046</internalNodes>
          <leafValues>-0.06541325 0.18536796</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.011302652</internalNodes>
          <leafValues>0.16039333 -0.0678359</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 -0.00658529</internalNodes>
          <leafValues>-0.5434209 0.018316166</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.0012173593</internalNodes>
          <leafValues>0.1364396 -0.085396856</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.100786775</internalNodes>
          <leafValues>-0.038154166 0.37219483</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.0140656065</internalNodes>
          <leafValues>-0.047746893 0.27920178</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.00037632108</internalNodes>
          <leafValues>0.18810073 -0.058219362</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.008183149</internalNodes>
          <leafValues>-0.8323628 0.012329012</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0021876101</internalNodes>
          <leafValues>-0.20589139 0.050072253</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.007113186</internalNodes>
          <leafValues>0.012411012 -0.9407267</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.051435217</internalNodes>
          <leafValues>-0.7872724 0.010025499</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.004077712</internalNodes>
          <leafValues>0.015735911 -0.6113215</leafValues></_>
        <_>
          <internalNodes>0 -1 907 0.00071954855</internalNodes>
          <leafValues>-0.035928763 0.30645365</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.0031481772</internalNodes>
          <leafValues>0.018870924 -0.58950084</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.017812416</internalNodes>
          <leafValues>0.19422624 -0.055165328</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.00046013674</internalNodes>
          <leafValues>0.21683414 -0.05301837</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.005059028</internalNodes>
          <leafValues>-0.39128777 0.030979866</leafValues></_>
        <_>
          <internalNodes>0 -1 997 0.0023186286</internalNodes>
          <leafValues>0.0366973 -0.30544975</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.008215796</internalNodes>
          <leafValues>0.2624184 -0.04744004</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.0008974145</internalNodes>
          <leafValues>-0.054180663 0.21148613</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.018101614</internalNodes>
          <leafValues>0.4052841 -0.02976857</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.0026624058</internalNodes>
          <leafValues>-0.5309712 0.026314758</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.008268737</internalNodes>
          <leafValues>-0.63168937 0.015501222</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.03526108</internalNodes>
          <leafValues>0.036137436 -0.29828447</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.00042305377</internalNodes>
          <leafValues>0.23397325 -0.04724234</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.004897586</internalNodes>
          <leafValues>0.024947768 -0.4918626</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.019841278</internalNodes>
          <leafValues>-0.1039719 0.11349432</leafValues></_>
        <_>
          <internalNodes>0 -1 172 7.105471e-05</internalNodes>
          <leafValues>0.16004734 -0.086822785</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.0030848272</internalNodes>
          <leafValues>0.017444778 -0.62832886</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.00042624254</internalNodes>
          <leafValues>0.20117095 -0.056820225</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.08128827</internalNodes>
          <leafValues>-0.77380186 0.015840018</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.0017518061</internalNodes>
          <leafValues>-0.07347886 0.14901252</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 0.0050820634</internalNodes>
          <leafValues>0.012880811 -0.7679659</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.6106503</internalNodes>
          <leafValues>-0.014006593 0.84929913</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.0072951857</internalNodes>
          <leafValues>0.021504357 -0.5997302</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.00033325277</internalNodes>
          <leafValues>-0.060812533 0.17723005</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.0045016157</internalNodes>
          <leafValues>-0.68098927 0.016147582</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.0016411855</internalNodes>
          <leafValues>-0.25750378 0.03722603</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.0005061353</internalNodes>
          <leafValues>0.2776029 -0.038550347</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.002855741</internalNodes>
          <leafValues>-0.3197671 0.03063335</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.029189387</internalNodes>
          <leafValues>-0.0607863 0.16964248</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.0004891845</internalNodes>
          <leafValues>0.24397543 -0.040055264</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.003549702</internalNodes>
          <leafValues>-0.47591284 0.021391168</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.002831108</internalNodes>
          <leafValues>-0.25005502 0.040689874</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.08036867</internalNodes>
          <leafValues>0.52109003 -0.022959461</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.014912579</internalNodes>
          <leafValues>0.047678445 -0.25199464</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.02905614</internalNodes>
          <leafValues>-0.023030184 0.4884737</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.006672982</internalNodes>
          <leafValues>-0.07130297 0.1606986</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.009769114</internalNodes>
          <leafValues>0.015553346 -0.61445963</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0003933435</internalNodes>
          <leafValues>0.21045738 -0.049759988</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.004019149</internalNodes>
          <leafValues>-0.5531314 0.025882354</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0027584499</internalNodes>
          <leafValues>0.013057825 -0.624238</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.015158167</internalNodes>
          <leafValues>0.58696544 -0.01887349</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.02328359</internalNodes>
          <leafValues>-0.0732529 0.14137942</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0028729758</internalNodes>
          <leafValues>-0.10704855 0.12556507</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.004428901</internalNodes>
          <leafValues>-0.048718534 0.2764446</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.13485958</internalNodes>
          <leafValues>0.025945012 -0.47539538</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.057342507</internalNodes>
          <leafValues>0.68781656 -0.019279072</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.0052275397</internalNodes>
          <leafValues>-0.06654888 0.15761721</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 0.0034682488</internalNodes>
          <leafValues>0.013697877 -0.7245093</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.5530239</internalNodes>
          <leafValues>0.60743904 -0.020975139</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1984415</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 987 0.019281464</internalNodes>
          <leafValues>-0.24654545 0.14064603</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.010126008</internalNodes>
          <leafValues>-0.3897643 0.06522607</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.015770776</internalNodes>
          <leafValues>0.18531989 -0.11456471</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.082550704</internalNodes>
          <leafValues>-0.07544255 0.31713563</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.052110516</internalNodes>
          <leafValues>0.29154655 -0.08275008</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.002665279</internalNodes>
          <leafValues>0.08283411 -0.16794275</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0030110143</internalNodes>
          <leafValues>0.039870214 -0.33396962</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.0003428192</internalNodes>
          <leafValues>-0.06110665 0.23607159</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.015192186</internalNodes>
          <leafValues>-0.09753639 0.1681452</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.02932672</internalNodes>
          <leafValues>0.14237455 -0.09985717</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.0070166625</internalNodes>
          <leafValues>0.17179595 -0.0873474</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 0.01276385</internalNodes>
          <leafValues>-0.06879009 0.19138458</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.10509297</internalNodes>
          <leafValues>0.17779422 -0.085532896</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.0075731184</internalNodes>
          <leafValues>-0.04770196 0.24153738</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.011898225</internalNodes>
          <leafValues>0.015543561 -0.64847326</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.0097996155</internalNodes>
          <leafValues>-0.47368672 0.024452308</leafValues></_>
        <_>
          <internalNodes>0 -1 513 3.3806922e-05</internalNodes>
          <leafValues>-0.102732025 0.1223078</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.0005011067</internalNodes>
          <leafValues>0.24735308 -0.06522967</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0060547628</internalNodes>
          <leafValues>0.021586174 -0.8279665</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0051866705</internalNodes>
          <leafValues>0.132991 -0.090827554</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.0374163</internalNodes>
          <leafValues>-0.07466778 0.17272475</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.003743908</internalNodes>
          <leafValues>0.031520426 -0.48333144</leafValues></_>
        <_>
          <internalNodes>0 -1 871 0.00021661146</internalNodes>
          <leafValues>-0.07661587 0.16812058</leafValues></_>
        <_>
          <internalNodes>0 -1 849 0.0034251877</internalNodes>
          <leafValues>0.053781614 -0.24243903</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.00030878332</internalNodes>
          <leafValues>0.19410829 -0.06688959</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0046575987</internalNodes>
          <leafValues>-0.30265749 0.043672007</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.010178309</internalNodes>
          <leafValues>0.08442682 -0.1396861</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.04522611</internalNodes>
          <leafValues>0.39757118 -0.03952495</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.027603548</internalNodes>
          <leafValues>0.03203903 -0.408856</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.31780523</internalNodes>
          <leafValues>-0.014924817 0.8289448</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.001071735</internalNodes>
          <leafValues>-0.12693262 0.085306525</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.010611969</internalNodes>
          <leafValues>-0.1336652 0.08136437</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.00074996904</internalNodes>
          <leafValues>-0.03537863 0.32881203</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.007838635</internalNodes>
          <leafValues>-0.2876476 0.04212917</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 0.0048571536</internalNodes>
          <leafValues>0.012540746 -0.7171492</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.022446467</internalNodes>
          <leafValues>0.019581582 -0.45359913</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.00046696136</internalNodes>
          <leafValues>-0.051633295 0.20606059</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.0029342687</internalNodes>
          <leafValues>0.035861295 -0.3161637</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.012192309</internalNodes>
          <leafValues>0.01716143 -0.63216835</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.00067932863</internalNodes>
          <leafValues>-0.037955746 0.28995776</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.0026946678</internalNodes>
          <leafValues>0.021585228 -0.5462392</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.0022267355</internalNodes>
          <leafValues>-0.16513726 0.061449252</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.040661708</internalNodes>
          <leafValues>0.31067038 -0.036532793</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.009637244</internalNodes>
          <leafValues>-0.085543424 0.123006284</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.18494263</internalNodes>
          <leafValues>0.78874844 -0.01644152</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.016681077</internalNodes>
          <leafValues>-0.06208073 0.1589528</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.013866449</internalNodes>
          <leafValues>0.017721867 -0.6442755</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.021605866</internalNodes>
          <leafValues>0.24680585 -0.05316807</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.008804703</internalNodes>
          <leafValues>-0.7739293 0.012689927</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 -0.0003117542</internalNodes>
          <leafValues>0.17902403 -0.058797553</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.27658337</internalNodes>
          <leafValues>-0.011428778 0.83853185</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.002930867</internalNodes>
          <leafValues>0.019171104 -0.6545392</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.002494392</internalNodes>
          <leafValues>-0.23811032 0.038617484</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.005293215</internalNodes>
          <leafValues>0.096815296 -0.113082364</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.007570164</internalNodes>
          <leafValues>-0.060261447 0.18030632</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.00030132275</internalNodes>
          <leafValues>0.05181057 -0.20977016</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.0007407175</internalNodes>
          <leafValues>-0.04381897 0.27397588</leafValues></_>
        <_>
          <internalNodes>0 -1 822 0.005263926</internalNodes>
          <leafValues>0.026712624 -0.43789</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.08024656</internalNodes>
          <leafValues>0.013467677 -0.68491197</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.010886328</internalNodes>
          <leafValues>0.012229067 -0.7110526</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.0026454013</internalNodes>
          <leafValues>-0.61210144 0.014431289</leafValues></_>
        <_>
          <internalNodes>0 -1 979 -0.0005464663</internalNodes>
          <leafValues>0.21921332 -0.047596537</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.039991308</internalNodes>
          <leafValues>-0.079158105 0.12892982</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.021331582</internalNodes>
          <leafValues>0.1872726 -0.07540619</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 -0.0019264277</internalNodes>
          <leafValues>-0.809811 0.015271508</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.17141853</internalNodes>
          <leafValues>-0.025366388 0.49678317</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.012742128</internalNodes>
          <leafValues>0.013416056 -0.82822996</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.00014479292</internalNodes>
          <leafValues>-0.104000084 0.10343881</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.01738599</internalNodes>
          <leafValues>0.022952488 -0.5487775</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.020416673</internalNodes>
          <leafValues>0.029355498 -0.32875708</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.011078313</internalNodes>
          <leafValues>0.28226724 -0.041895363</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.0016113805</internalNodes>
          <leafValues>-0.22179274 0.051882107</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.0808977</internalNodes>
          <leafValues>-0.017849455 0.6919172</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.1429895</internalNodes>
          <leafValues>0.06391797 -0.16807671</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.023668524</internalNodes>
          <leafValues>0.19178514 -0.05514018</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.097333185</internalNodes>
          <leafValues>0.052225213 -0.21418004</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.040028</internalNodes>
          <leafValues>-0.06592345 0.16850571</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0021374887</internalNodes>
          <leafValues>-0.1489354 0.07440209</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.0029546125</internalNodes>
          <leafValues>0.027772829 -0.3732375</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.08315705</internalNodes>
          <leafValues>0.88880587 -0.014198199</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.12771624</internalNodes>
          <leafValues>0.67021716 -0.011481771</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.0007338128</internalNodes>
          <leafValues>-0.067042634 0.14622165</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.00047036714</internalNodes>
          <leafValues>-0.04570415 0.22974981</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.010247534</internalNodes>
          <leafValues>0.01682684 -0.582455</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.009170642</internalNodes>
          <leafValues>0.17557916 -0.062489912</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.00081099203</internalNodes>
          <leafValues>0.14593996 -0.09341609</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.026384313</internalNodes>
          <leafValues>0.010568764 -0.9265575</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.91827965</internalNodes>
          <leafValues>-0.56998354 0.015345858</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.002980458</internalNodes>
          <leafValues>-0.5541437 0.017552093</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.004254042</internalNodes>
          <leafValues>0.029722499 -0.3092628</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.0005540033</internalNodes>
          <leafValues>0.26086548 -0.038955186</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.00046259747</internalNodes>
          <leafValues>-0.039977036 0.24621941</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0029216642</internalNodes>
          <leafValues>-0.445774 0.022511842</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.0054695774</internalNodes>
          <leafValues>-0.07852121 0.13333268</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 0.004941903</internalNodes>
          <leafValues>0.016032662 -0.6045603</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.3134461</internalNodes>
          <leafValues>0.011254727 -0.7314281</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0052466746</internalNodes>
          <leafValues>-0.05083412 0.20814836</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.0025301576</internalNodes>
          <leafValues>0.062427316 -0.19333224</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.0025890018</internalNodes>
          <leafValues>-0.429192 0.024619857</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.00335374</internalNodes>
          <leafValues>-0.3192842 0.028922152</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0617149</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 405 0.1740594</internalNodes>
          <leafValues>-0.16534 0.3605547</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.021892462</internalNodes>
          <leafValues>0.1097587 -0.22500189</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.012603763</internalNodes>
          <leafValues>-0.078094274 0.26602015</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.01434887</internalNodes>
          <leafValues>-0.11881743 0.15408786</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.0014358007</internalNodes>
          <leafValues>-0.16387331 0.08826302</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.0037803291</internalNodes>
          <leafValues>-0.07171832 0.17986283</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.012287536</internalNodes>
          <leafValues>-0.36587608 0.02989506</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.0016085065</internalNodes>
          <leafValues>-0.15657273 0.10433352</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.0006252588</internalNodes>
          <leafValues>0.30794778 -0.054499984</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 0.0014974036</internalNodes>
          <leafValues>0.08076567 -0.19647346</leafValues></_>
        <_>
          <internalNodes>0 -1 819 0.0048957737</internalNodes>
          <leafValues>0.026618734 -0.34182808</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.00034129358</internalNodes>
          <leafValues>0.21259916 -0.06007406</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.0020181725</internalNodes>
          <leafValues>-0.15164484 0.09077403</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.036390692</internalNodes>
          <leafValues>0.019924793 -0.72955483</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.018471247</internalNodes>
          <leafValues>0.02111165 -0.62966216</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.0049887486</internalNodes>
          <leafValues>-0.08513257 0.15627624</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.16604072</internalNodes>
          <leafValues>0.73371273 -0.016079757</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 0.0036932286</internalNodes>
          <leafValues>0.048164222 -0.26039737</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.0004921538</internalNodes>
          <leafValues>-0.05270124 0.23529863</leafValues></_>
        <_>
          <internalNodes>0 -1 768 0.0033699942</internalNodes>
          <leafValues>0.030048667 -0.3369853</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.04565209</internalNodes>
          <leafValues>0.16585748 -0.07650399</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.021703452</internalNodes>
          <leafValues>-0.030656612 0.40881854</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.009860536</internalNodes>
          <leafValues>-0.028911024 0.39232326</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.0019823308</internalNodes>
          <leafValues>0.048211087 -0.2586085</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.009252315</internalNodes>
          <leafValues>-0.37648627 0.032820135</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.0054149656</internalNodes>
          <leafValues>0.03344455 -0.32643205</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.0004144921</internalNodes>
          <leafValues>-0.056534603 0.21915537</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.07840808</internalNodes>
          <leafValues>-0.12186773 0.09859979</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.0037444786</internalNodes>
          <leafValues>-0.46809477 0.0146859875</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.00036544108</internalNodes>
          <leafValues>0.21730296 -0.05351879</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.0019711151</internalNodes>
          <leafValues>-0.22079965 0.05067401</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.034716234</internalNodes>
          <leafValues>0.016514521 -0.5503049</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.00066073326</internalNodes>
          <leafValues>0.26667565 -0.04077134</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.0694128</internalNodes>
          <leafValues>0.8299484 -0.01158269</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.0032787859</internalNodes>
          <leafValues>0.180263 -0.057333097</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.008083262</internalNodes>
          <leafValues>-0.054383747 0.24128637</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.010533167</internalNodes>
          <leafValues>-0.5315509 0.022008602</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.0035939305</internalNodes>
          <leafValues>0.08510379 -0.12654136</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.0035349266</internalNodes>
          <leafValues>-0.44819966 0.027836442</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.0038253306</internalNodes>
          <leafValues>0.0799144 -0.13239673</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.022932094</internalNodes>
          <leafValues>-0.04494519 0.2750038</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.0061794026</internalNodes>
          <leafValues>0.021327581 -0.52640945</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.018651184</internalNodes>
          <leafValues>0.22283879 -0.04634896</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 -0.013071364</internalNodes>
          <leafValues>-0.6108601 0.018795377</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.038949993</internalNodes>
          <leafValues>0.42748657 -0.025476597</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.0004084303</internalNodes>
          <leafValues>-0.049051724 0.21249913</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.0028616395</internalNodes>
          <leafValues>0.016708944 -0.63981116</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.0044512674</internalNodes>
          <leafValues>0.01467805 -0.6146622</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.007735065</internalNodes>
          <leafValues>0.012258275 -0.70040566</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.00044511876</internalNodes>
          <leafValues>0.18317837 -0.05613421</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.0014367397</internalNodes>
          <leafValues>-0.16785373 0.060869668</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.006598137</internalNodes>
          <leafValues>0.31656176 -0.03479322</leafValues></_>
        <_>
          <internalNodes>0 -1 332 3.4080214e-05</internalNodes>
          <leafValues>-0.08225806 0.1248219</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.027213778</internalNodes>
          <leafValues>-0.6657008 0.016233752</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.0036172327</internalNodes>
          <leafValues>-0.40220618 0.0226296</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.007716519</internalNodes>
          <leafValues>0.015928412 -0.60712326</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.00058636814</internalNodes>
          <leafValues>0.08326382 -0.12403084</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.6798086</internalNodes>
          <leafValues>-0.58423173 0.016782535</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.00038202395</internalNodes>
          <leafValues>-0.055551752 0.20643151</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.0020463883</internalNodes>
          <leafValues>-0.34387627 0.03311653</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.0026028014</internalNodes>
          <leafValues>0.16408545 -0.065108225</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.0028022297</internalNodes>
          <leafValues>-0.07040314 0.1629715</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.05737862</internalNodes>
          <leafValues>0.6674486 -0.013875535</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.0075762165</internalNodes>
          <leafValues>-0.62853533 0.019947171</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0067972564</internalNodes>
          <leafValues>0.0107526025 -0.8284137</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.0008566278</internalNodes>
          <leafValues>0.15056702 -0.0737019</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.01628201</internalNodes>
          <leafValues>-0.056329194 0.17999792</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.43349057</internalNodes>
          <leafValues>0.26508024 -0.045921106</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.01167327</internalNodes>
          <leafValues>-0.28522915 0.040226094</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0316692</internalNodes>
          <leafValues>0.6882502 -0.018416526</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.0030697465</internalNodes>
          <leafValues>0.029323155 -0.42558825</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0004423436</internalNodes>
          <leafValues>0.20984335 -0.05249871</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.010045158</internalNodes>
          <leafValues>-0.22733857 0.049944475</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.38852283</internalNodes>
          <leafValues>-0.0113682905 0.8517162</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.00017588187</internalNodes>
          <leafValues>-0.12020812 0.08907168</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.00065623026</internalNodes>
          <leafValues>-0.035304617 0.3084058</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.046181474</internalNodes>
          <leafValues>-0.82482326 0.01436924</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0011209376</internalNodes>
          <leafValues>-0.28649047 0.034178935</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.0003919253</internalNodes>
          <leafValues>-0.04682561 0.2106583</leafValues></_>
        <_>
          <internalNodes>0 -1 848 0.0018348871</internalNodes>
          <leafValues>0.05327671 -0.18660747</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.016579723</internalNodes>
          <leafValues>0.33196405 -0.031969447</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.07654867</internalNodes>
          <leafValues>0.13530469 -0.08319987</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.39129478</internalNodes>
          <leafValues>-0.4719865 0.022294717</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.019139508</internalNodes>
          <leafValues>0.17203435 -0.06723933</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.006198464</internalNodes>
          <leafValues>-0.092642635 0.14629559</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.00046097476</internalNodes>
          <leafValues>-0.122154094 0.086860225</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.00016496136</internalNodes>
          <leafValues>0.1185578 -0.09196192</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.09638642</internalNodes>
          <leafValues>-0.0647327 0.1739814</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.11217295</internalNodes>
          <leafValues>0.08033947 -0.17413118</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.022976153</internalNodes>
          <leafValues>0.07012238 -0.1726591</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.020218235</internalNodes>
          <leafValues>0.14934283 -0.08702304</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.03540343</internalNodes>
          <leafValues>0.19015811 -0.06414524</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.40674892</internalNodes>
          <leafValues>0.023068575 -0.48750943</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.0008402741</internalNodes>
          <leafValues>-0.2058268 0.054886986</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.0063291313</internalNodes>
          <leafValues>0.014248706 -0.6918647</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.00041267494</internalNodes>
          <leafValues>-0.056743465 0.21297066</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.005200955</internalNodes>
          <leafValues>0.035292998 -0.30577865</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.014964519</internalNodes>
          <leafValues>0.35732135 -0.029965062</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.001918846</internalNodes>
          <leafValues>0.028396348 -0.4046884</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.023816744</internalNodes>
          <leafValues>-0.062311377 0.18512811</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects><_>0 0 1 10 -1.</_><_>0 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 4 -1.</_><_>2 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 8 -1.</_><_>0 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 1 -1.</_><_>3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 6 -1.</_><_>0 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 4 -1.</_><_>3 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 8 -1.</_><_>0 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 1 -1.</_><_>4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 8 -1.</_><_>0 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 12 -1.</_><_>0 0 4 6 2.</_><_>4 6 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 24 -1.</_><_>4 0 4 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 10 1 -1.</_><_>5 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 5 3 -1.</_><_>0 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 15 23 -1.</_><_>5 0 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 18 4 -1.</_><_>6 0 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 18 24 -1.</_><_>6 0 6 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 21 2 -1.</_><_>7 0 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 1 -1.</_><_>8 0 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 10 14 -1.</_><_>0 7 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 5 -1.</_><_>12 0 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 16 -1.</_><_>0 0 12 8 2.</_><_>12 8 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 13 12 -1.</_><_>0 6 13 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 15 24 -1.</_><_>0 12 15 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 16 24 -1.</_><_>0 12 16 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 17 8 -1.</_><_>0 4 17 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 23 24 -1.</_><_>0 12 23 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 6 -1.</_><_>0 2 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>0 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 2 8 -1.</_><_>0 1 1 4 2.</_><_>1 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 2 4 -1.</_><_>0 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 6 1 -1.</_><_>3 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 10 1 -1.</_><_>5 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 12 14 -1.</_><_>6 1 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 11 -1.</_><_>8 1 8 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 13 20 -1.</_><_>0 11 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 9 -1.</_><_>0 4 24 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 2 -1.</_><_>1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 22 -1.</_><_>0 2 1 11 2.</_><_>1 13 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 1 -1.</_><_>2 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 7 -1.</_><_>2 2 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 21 -1.</_><_>2 2 2 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 11 -1.</_><_>8 2 8 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 12 -1.</_><_>8 2 8 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 21 -1.</_><_>12 2 12 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 23 12 -1.</_><_>0 8 23 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 4 2 -1.</_><_>2 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 4 3 -1.</_><_>2 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 4 6 -1.</_><_>2 3 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 6 19 -1.</_><_>2 3 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 9 11 -1.</_><_>3 3 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 8 2 -1.</_><_>4 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 5 21 -1.</_><_>0 10 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 7 -1.</_><_>8 3 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 19 9 -1.</_><_>0 6 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 4 6 -1.</_><_>2 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 16 -1.</_><_>2 4 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 18 -1.</_><_>2 4 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 8 -1.</_><_>0 4 3 4 2.</_><_>3 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 5 4 -1.</_><_>0 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 10 18 -1.</_><_>0 4 5 9 2.</_><_>5 13 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 14 8 -1.</_><_>0 4 7 4 2.</_><_>7 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 14 10 -1.</_><_>0 4 7 5 2.</_><_>7 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 8 6 -1.</_><_>0 7 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 3 -1.</_><_>8 4 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 18 -1.</_><_>12 4 12 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 18 -1.</_><_>0 10 24 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 4 -1.</_><_>1 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 4 -1.</_><_>0 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 16 -1.</_><_>2 5 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 15 -1.</_><_>3 5 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 15 -1.</_><_>4 5 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 7 15 -1.</_><_>0 10 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 14 19 -1.</_><_>7 5 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 16 16 -1.</_><_>0 5 8 8 2.</_><_>8 13 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 16 12 -1.</_><_>8 5 8 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 22 16 -1.</_><_>11 5 11 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 8 -1.</_><_>12 5 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 3 -1.</_><_>0 6 24 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 1 12 -1.</_><_>0 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 1 18 -1.</_><_>0 15 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 18 -1.</_><_>0 6 1 9 2.</_><_>1 15 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 3 12 -1.</_><_>0 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 5 -1.</_><_>3 6 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 9 -1.</_><_>3 6 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 16 -1.</_><_>3 6 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 8 -1.</_><_>0 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 12 18 -1.</_><_>0 6 6 9 2.</_><_>6 15 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 14 6 -1.</_><_>0 6 7 3 2.</_><_>7 9 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 14 -1.</_><_>0 13 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 20 10 -1.</_><_>0 6 10 5 2.</_><_>10 11 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 24 18 -1.</_><_>0 6 12 9 2.</_><_>12 15 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 18 3 -1.</_><_>0 7 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 2 1 -1.</_><_>1 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 1 8 -1.</_><_>0 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 2 10 -1.</_><_>0 7 1 5 2.</_><_>1 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 8 12 -1.</_><_>0 7 4 6 2.</_><_>4 13 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 12 12 -1.</_><_>0 7 6 6 2.</_><_>6 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 14 6 -1.</_><_>0 7 7 3 2.</_><_>7 10 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 16 4 -1.</_><_>0 7 8 2 2.</_><_>8 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 4 -1.</_><_>2 8 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 9 -1.</_><_>2 8 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 24 8 -1.</_><_>8 8 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 23 12 -1.</_><_>0 12 23 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 1 10 -1.</_><_>0 14 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 9 15 -1.</_><_>3 9 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 12 12 -1.</_><_>4 9 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 21 14 -1.</_><_>7 9 7 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 7 -1.</_><_>8 9 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 13 -1.</_><_>8 9 8 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 9 3 -1.</_><_>0 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 18 4 -1.</_><_>0 9 9 2 2.</_><_>9 11 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 14 -1.</_><_>0 9 12 7 2.</_><_>12 16 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 6 6 -1.</_><_>2 10 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 8 14 -1.</_><_>0 10 4 7 2.</_><_>4 17 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 15 12 -1.</_><_>5 10 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 21 4 -1.</_><_>7 10 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 21 13 -1.</_><_>7 10 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 8 8 -1.</_><_>0 14 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 18 13 -1.</_><_>6 11 6 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 18 13 -1.</_><_>9 11 9 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 9 6 -1.</_><_>3 12 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 9 10 -1.</_><_>3 12 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 8 10 -1.</_><_>0 12 4 5 2.</_><_>4 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 10 10 -1.</_><_>5 12 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 7 4 -1.</_><_>0 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 8 4 -1.</_><_>0 14 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 9 9 -1.</_><_>3 13 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 10 8 -1.</_><_>0 13 5 4 2.</_><_>5 17 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 1 -1.</_><_>1 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 1 10 -1.</_><_>0 19 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 4 4 -1.</_><_>0 14 2 2 2.</_><_>2 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 12 5 -1.</_><_>4 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 12 8 -1.</_><_>4 14 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 6 4 -1.</_><_>0 15 3 2 2.</_><_>3 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 12 7 -1.</_><_>4 15 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 12 4 -1.</_><_>0 16 6 2 2.</_><_>6 18 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 14 3 -1.</_><_>7 16 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 16 1 -1.</_><_>8 16 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 16 8 -1.</_><_>0 16 8 4 2.</_><_>8 20 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 24 6 -1.</_><_>0 18 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 2 2 -1.</_><_>0 17 1 1 2.</_><_>1 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 12 5 -1.</_><_>4 17 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 14 1 -1.</_><_>7 17 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 2 6 -1.</_><_>1 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 2 6 -1.</_><_>0 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 19 6 -1.</_><_>0 20 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 24 6 -1.</_><_>0 20 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 4 5 -1.</_><_>2 19 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 6 5 -1.</_><_>2 19 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 4 4 -1.</_><_>0 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 1 -1.</_><_>2 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 2 -1.</_><_>2 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 6 3 -1.</_><_>2 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 4 2 -1.</_><_>2 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 2 -1.</_><_>3 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 8 2 -1.</_><_>4 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 8 2 -1.</_><_>0 23 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 9 2 -1.</_><_>0 23 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 4 1 -1.</_><_>2 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 1 6 -1.</_><_>1 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 3 7 -1.</_><_>2 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 8 8 -1.</_><_>1 0 4 4 2.</_><_>5 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 8 -1.</_><_>7 0 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 14 5 -1.</_><_>8 0 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 11 -1.</_><_>8 0 7 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 23 6 -1.</_><_>1 2 23 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 23 9 -1.</_><_>1 3 23 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 23 12 -1.</_><_>1 4 23 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 6 13 -1.</_><_>4 1 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 8 4 -1.</_><_>1 1 4 2 2.</_><_>5 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 16 14 -1.</_><_>1 1 8 7 2.</_><_>9 8 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 18 1 -1.</_><_>10 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 2 14 -1.</_><_>2 2 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 4 8 -1.</_><_>1 2 2 4 2.</_><_>3 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 6 14 -1.</_><_>1 2 3 7 2.</_><_>4 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 3 16 -1.</_><_>1 10 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 12 19 -1.</_><_>5 2 4 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 14 4 -1.</_><_>1 2 7 2 2.</_><_>8 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 12 6 -1.</_><_>1 4 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 20 12 -1.</_><_>1 6 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 23 12 -1.</_><_>1 6 23 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 2 4 -1.</_><_>1 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 6 16 -1.</_><_>3 3 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 6 18 -1.</_><_>3 3 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 9 8 -1.</_><_>4 3 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 8 10 -1.</_><_>1 3 4 5 2.</_><_>5 8 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 12 11 -1.</_><_>5 3 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 21 20 -1.</_><_>1 13 21 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 5 12 -1.</_><_>1 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 2 18 -1.</_><_>1 5 1 9 2.</_><_>2 14 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 3 10 -1.</_><_>2 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 9 5 -1.</_><_>4 5 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 14 14 -1.</_><_>8 5 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 16 14 -1.</_><_>1 5 8 7 2.</_><_>9 12 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 9 15 -1.</_><_>4 6 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 21 8 -1.</_><_>1 10 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 2 8 -1.</_><_>1 7 1 4 2.</_><_>2 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 12 2 -1.</_><_>5 7 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 7 10 -1.</_><_>1 12 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 16 10 -1.</_><_>1 8 8 5 2.</_><_>9 13 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 11 3 -1.</_><_>1 9 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 2 10 -1.</_><_>1 9 1 5 2.</_><_>2 14 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 4 4 -1.</_><_>1 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 2 2 -1.</_><_>2 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 2 5 -1.</_><_>2 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 4 4 -1.</_><_>1 10 2 2 2.</_><_>3 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 4 4 -1.</_><_>1 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 3 8 -1.</_><_>2 12 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 4 4 -1.</_><_>1 12 2 2 2.</_><_>3 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 11 8 -1.</_><_>1 16 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 21 8 -1.</_><_>1 16 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 2 6 -1.</_><_>1 13 1 3 2.</_><_>2 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 8 10 -1.</_><_>1 13 4 5 2.</_><_>5 18 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 22 10 -1.</_><_>1 18 22 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 15 10 -1.</_><_>6 14 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 10 6 -1.</_><_>1 15 5 3 2.</_><_>6 18 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 18 3 -1.</_><_>1 16 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 19 8 -1.</_><_>1 19 19 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 2 2 -1.</_><_>1 16 1 1 2.</_><_>2 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 8 8 -1.</_><_>1 16 4 4 2.</_><_>5 20 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 10 8 -1.</_><_>1 16 5 4 2.</_><_>6 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 12 8 -1.</_><_>1 16 6 4 2.</_><_>7 20 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 19 3 5 -1.</_><_>2 19 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 2 2 -1.</_><_>1 20 1 1 2.</_><_>2 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 22 2 -1.</_><_>1 23 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 23 2 -1.</_><_>1 23 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 8 13 -1.</_><_>6 0 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 12 2 -1.</_><_>2 0 6 1 2.</_><_>8 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 12 24 -1.</_><_>2 0 6 12 2.</_><_>8 12 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 18 18 -1.</_><_>2 0 9 9 2.</_><_>11 9 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 11 10 -1.</_><_>2 5 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 15 6 -1.</_><_>2 2 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 17 9 -1.</_><_>2 3 17 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 19 18 -1.</_><_>2 6 19 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 8 6 -1.</_><_>2 1 4 3 2.</_><_>6 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 12 17 -1.</_><_>6 1 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 5 3 -1.</_><_>2 2 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 7 15 -1.</_><_>2 6 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 21 20 -1.</_><_>9 1 7 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 19 15 -1.</_><_>2 6 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 21 6 -1.</_><_>2 3 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 10 -1.</_><_>4 2 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 6 -1.</_><_>2 2 3 3 2.</_><_>5 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 8 -1.</_><_>2 2 3 4 2.</_><_>5 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 14 22 -1.</_><_>9 2 7 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 12 2 -1.</_><_>2 3 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 18 22 -1.</_><_>2 13 18 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 21 18 -1.</_><_>2 11 21 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 21 20 -1.</_><_>2 12 21 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 3 6 -1.</_><_>3 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 4 21 -1.</_><_>2 10 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 8 9 -1.</_><_>2 6 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 20 16 -1.</_><_>2 11 20 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 4 10 -1.</_><_>2 9 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 12 15 -1.</_><_>8 4 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 22 12 -1.</_><_>2 10 22 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 2 2 -1.</_><_>2 5 1 1 2.</_><_>3 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 5 8 -1.</_><_>2 9 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 22 19 -1.</_><_>13 5 11 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 3 1 -1.</_><_>3 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 12 3 -1.</_><_>6 6 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 5 9 -1.</_><_>2 9 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 19 18 -1.</_><_>2 15 19 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 22 16 -1.</_><_>2 15 22 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 2 2 -1.</_><_>2 8 1 1 2.</_><_>3 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 10 5 -1.</_><_>7 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 2 4 -1.</_><_>2 9 1 2 2.</_><_>3 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 4 10 -1.</_><_>4 9 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 18 14 -1.</_><_>2 16 18 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 21 14 -1.</_><_>2 16 21 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 3 12 -1.</_><_>3 10 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 4 6 -1.</_><_>2 10 2 3 2.</_><_>4 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 6 8 -1.</_><_>2 10 3 4 2.</_><_>5 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 21 5 -1.</_><_>9 10 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 2 2 -1.</_><_>2 12 1 1 2.</_><_>3 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 5 4 -1.</_><_>2 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 19 2 -1.</_><_>2 14 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 4 10 -1.</_><_>2 14 2 5 2.</_><_>4 19 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 16 3 -1.</_><_>2 15 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 3 8 -1.</_><_>3 15 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 21 4 -1.</_><_>9 15 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 16 2 2 -1.</_><_>2 16 1 1 2.</_><_>3 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 22 6 -1.</_><_>2 20 22 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 6 4 -1.</_><_>2 22 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 3 24 -1.</_><_>4 0 1 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 6 15 -1.</_><_>6 0 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 5 15 -1.</_><_>3 5 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 7 18 -1.</_><_>3 6 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 8 3 -1.</_><_>3 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 16 15 -1.</_><_>3 5 16 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 24 -1.</_><_>3 12 18 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 21 12 -1.</_><_>3 4 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 18 8 -1.</_><_>9 1 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 16 2 -1.</_><_>3 2 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 17 22 -1.</_><_>3 12 17 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 1 6 -1.</_><_>3 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 3 3 -1.</_><_>3 3 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 4 3 -1.</_><_>3 3 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 12 8 -1.</_><_>7 2 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 10 6 -1.</_><_>3 2 5 3 2.</_><_>8 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 12 6 -1.</_><_>3 2 6 3 2.</_><_>9 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 20 22 -1.</_><_>13 2 10 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 20 9 -1.</_><_>3 5 20 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 2 2 -1.</_><_>3 3 1 1 2.</_><_>4 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 4 2 -1.</_><_>3 3 2 1 2.</_><_>5 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 6 13 -1.</_><_>5 3 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 8 3 -1.</_><_>3 4 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 10 8 -1.</_><_>3 4 5 4 2.</_><_>8 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 18 8 -1.</_><_>9 4 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 7 6 -1.</_><_>3 6 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 16 10 -1.</_><_>3 9 16 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 17 6 -1.</_><_>3 7 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 4 2 -1.</_><_>3 6 2 1 2.</_><_>5 7 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 18 18 -1.</_><_>3 12 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 21 17 -1.</_><_>10 7 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 19 4 -1.</_><_>3 9 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 18 2 -1.</_><_>9 8 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 18 16 -1.</_><_>3 8 9 8 2.</_><_>12 16 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 17 16 -1.</_><_>3 16 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 18 3 -1.</_><_>3 9 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 6 14 -1.</_><_>3 9 3 7 2.</_><_>6 16 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 6 2 -1.</_><_>5 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 3 6 -1.</_><_>3 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 20 4 -1.</_><_>3 12 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 20 6 -1.</_><_>3 13 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 2 4 -1.</_><_>3 11 1 2 2.</_><_>4 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 16 12 -1.</_><_>3 12 8 6 2.</_><_>11 18 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 16 12 -1.</_><_>3 16 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 3 8 -1.</_><_>4 13 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 4 4 -1.</_><_>3 13 2 2 2.</_><_>5 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 19 9 -1.</_><_>3 18 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 10 5 -1.</_><_>8 16 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 1 2 -1.</_><_>3 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 6 6 -1.</_><_>3 21 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 4 3 -1.</_><_>3 21 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 4 14 -1.</_><_>6 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 6 6 -1.</_><_>4 0 3 3 2.</_><_>7 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 10 2 -1.</_><_>9 0 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 5 18 -1.</_><_>4 6 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 18 18 -1.</_><_>10 0 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 24 -1.</_><_>11 0 7 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 16 15 -1.</_><_>4 5 16 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 17 6 -1.</_><_>4 2 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 2 2 -1.</_><_>4 1 1 1 2.</_><_>5 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 4 11 -1.</_><_>6 1 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 15 7 -1.</_><_>9 1 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 16 22 -1.</_><_>4 12 16 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 17 6 -1.</_><_>4 3 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 2 2 -1.</_><_>4 2 1 1 2.</_><_>5 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 9 11 -1.</_><_>7 2 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 6 6 -1.</_><_>4 4 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 13 20 -1.</_><_>4 12 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 16 22 -1.</_><_>4 13 16 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 8 14 -1.</_><_>4 3 4 7 2.</_><_>8 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 10 6 -1.</_><_>4 3 5 3 2.</_><_>9 6 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 16 14 -1.</_><_>4 10 16 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 17 20 -1.</_><_>4 13 17 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 2 3 -1.</_><_>4 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 10 6 -1.</_><_>4 4 5 3 2.</_><_>9 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 2 6 -1.</_><_>4 5 1 3 2.</_><_>5 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 6 3 -1.</_><_>4 6 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 7 6 -1.</_><_>4 7 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 3 4 -1.</_><_>5 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 4 3 -1.</_><_>4 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 7 18 2 -1.</_><_>10 7 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 7 20 3 -1.</_><_>4 8 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 16 4 -1.</_><_>4 8 8 2 2.</_><_>12 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 20 2 -1.</_><_>4 8 10 1 2.</_><_>14 9 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 3 4 -1.</_><_>4 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 16 14 -1.</_><_>4 10 8 7 2.</_><_>12 17 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 20 8 -1.</_><_>4 10 10 4 2.</_><_>14 14 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 8 8 -1.</_><_>4 11 4 4 2.</_><_>8 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 7 6 -1.</_><_>4 14 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 2 2 -1.</_><_>4 12 1 1 2.</_><_>5 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 3 6 -1.</_><_>4 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 5 4 -1.</_><_>4 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 8 4 -1.</_><_>4 14 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 2 2 -1.</_><_>4 13 1 1 2.</_><_>5 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 14 3 -1.</_><_>4 14 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 19 10 -1.</_><_>4 18 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 6 4 -1.</_><_>6 15 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 2 2 -1.</_><_>4 16 1 1 2.</_><_>5 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 6 4 -1.</_><_>6 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 20 5 -1.</_><_>14 16 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 3 3 -1.</_><_>4 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 6 4 -1.</_><_>6 20 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 4 4 -1.</_><_>5 0 2 2 2.</_><_>7 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 3 2 -1.</_><_>5 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 6 11 -1.</_><_>8 0 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 8 4 -1.</_><_>5 0 4 2 2.</_><_>9 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 5 6 -1.</_><_>5 2 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 18 1 -1.</_><_>14 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 12 2 -1.</_><_>5 1 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 12 9 -1.</_><_>5 3 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 9 -1.</_><_>5 3 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 9 -1.</_><_>5 3 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 15 -1.</_><_>5 5 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 16 8 -1.</_><_>5 4 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 19 2 -1.</_><_>5 1 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 19 9 -1.</_><_>5 3 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 6 1 -1.</_><_>7 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 4 11 -1.</_><_>7 1 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 6 20 -1.</_><_>8 1 3 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 8 12 -1.</_><_>5 5 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 11 9 -1.</_><_>5 4 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 14 12 -1.</_><_>5 5 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 17 2 -1.</_><_>5 2 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 8 2 -1.</_><_>5 2 4 1 2.</_><_>9 3 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 18 22 -1.</_><_>14 2 9 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 15 12 -1.</_><_>5 6 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 2 2 -1.</_><_>5 4 1 1 2.</_><_>6 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 12 4 -1.</_><_>9 4 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 14 18 -1.</_><_>5 13 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 17 12 -1.</_><_>5 10 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 1 6 -1.</_><_>5 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 3 4 -1.</_><_>6 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 14 14 -1.</_><_>5 13 14 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 16 6 -1.</_><_>5 8 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 7 16 2 -1.</_><_>5 7 8 1 2.</_><_>13 8 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 2 6 -1.</_><_>5 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 16 2 -1.</_><_>5 8 8 1 2.</_><_>13 9 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 18 2 -1.</_><_>5 8 9 1 2.</_><_>14 9 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 18 4 -1.</_><_>5 8 9 2 2.</_><_>14 10 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 7 3 -1.</_><_>5 10 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 16 3 -1.</_><_>5 10 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 3 4 -1.</_><_>5 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 18 6 -1.</_><_>11 10 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 9 4 -1.</_><_>5 12 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 1 4 -1.</_><_>5 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 3 2 -1.</_><_>6 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 6 8 -1.</_><_>5 15 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 2 2 -1.</_><_>5 12 1 1 2.</_><_>6 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 4 4 -1.</_><_>5 12 2 2 2.</_><_>7 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 3 10 -1.</_><_>6 13 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 10 8 -1.</_><_>10 13 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 12 6 -1.</_><_>5 16 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 14 4 -1.</_><_>5 15 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 1 4 -1.</_><_>5 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 14 8 -1.</_><_>5 19 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 2 2 -1.</_><_>5 16 1 1 2.</_><_>6 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 6 2 -1.</_><_>7 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 7 3 -1.</_><_>5 18 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 16 6 -1.</_><_>5 20 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 18 6 -1.</_><_>5 20 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 3 1 -1.</_><_>6 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 2 3 -1.</_><_>5 20 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 11 4 -1.</_><_>5 21 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 19 3 -1.</_><_>5 20 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 2 2 -1.</_><_>5 20 1 1 2.</_><_>6 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 3 4 -1.</_><_>5 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 8 2 -1.</_><_>5 21 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 21 2 2 -1.</_><_>5 21 1 1 2.</_><_>6 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 9 16 -1.</_><_>9 0 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 24 -1.</_><_>10 0 4 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 10 4 -1.</_><_>11 0 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 10 23 -1.</_><_>11 0 5 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 16 -1.</_><_>6 0 7 8 2.</_><_>13 8 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 9 2 -1.</_><_>6 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 10 12 -1.</_><_>6 4 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 22 -1.</_><_>6 11 12 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 6 -1.</_><_>6 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 2 16 -1.</_><_>6 1 1 8 2.</_><_>7 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 9 6 -1.</_><_>9 1 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 6 7 -1.</_><_>9 1 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 6 18 -1.</_><_>9 1 3 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 12 6 -1.</_><_>6 3 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 6 7 -1.</_><_>9 2 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 12 8 -1.</_><_>6 6 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 14 20 -1.</_><_>6 12 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 11 12 -1.</_><_>6 7 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 12 12 -1.</_><_>6 9 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 16 6 -1.</_><_>6 5 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 2 2 -1.</_><_>6 4 1 1 2.</_><_>7 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 12 2 -1.</_><_>10 4 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 12 6 -1.</_><_>6 6 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 2 1 -1.</_><_>7 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 2 6 -1.</_><_>6 7 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 14 4 -1.</_><_>6 6 7 2 2.</_><_>13 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 4 2 -1.</_><_>6 7 2 1 2.</_><_>8 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 2 6 -1.</_><_>6 9 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 3 6 -1.</_><_>6 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 13 16 -1.</_><_>6 15 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 3 2 -1.</_><_>6 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 5 6 -1.</_><_>6 11 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 18 11 -1.</_><_>12 9 6 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 10 3 -1.</_><_>6 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 10 4 -1.</_><_>6 10 5 2 2.</_><_>11 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 4 4 -1.</_><_>8 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 6 4 -1.</_><_>6 11 3 2 2.</_><_>9 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 12 4 -1.</_><_>6 11 6 2 2.</_><_>12 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 11 12 -1.</_><_>6 15 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 14 9 -1.</_><_>6 14 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 14 12 -1.</_><_>6 16 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 2 6 -1.</_><_>6 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 4 2 -1.</_><_>6 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 4 6 -1.</_><_>6 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 8 4 -1.</_><_>6 13 4 2 2.</_><_>10 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 6 4 -1.</_><_>6 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 4 4 -1.</_><_>6 14 2 2 2.</_><_>8 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 7 3 -1.</_><_>6 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 11 9 -1.</_><_>6 17 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 18 7 -1.</_><_>12 15 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 7 2 -1.</_><_>6 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 13 9 -1.</_><_>6 18 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 6 6 -1.</_><_>8 16 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 6 3 -1.</_><_>6 19 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 9 6 -1.</_><_>6 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 12 6 -1.</_><_>6 20 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 2 2 -1.</_><_>6 19 1 1 2.</_><_>7 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 6 1 -1.</_><_>8 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 6 2 -1.</_><_>8 20 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 18 3 -1.</_><_>15 20 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 2 2 -1.</_><_>6 21 1 1 2.</_><_>7 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 2 2 -1.</_><_>6 22 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 3 3 -1.</_><_>6 22 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 4 2 -1.</_><_>6 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 14 2 -1.</_><_>6 23 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 2 2 -1.</_><_>7 0 1 1 2.</_><_>8 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 7 10 -1.</_><_>7 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 14 24 -1.</_><_>14 0 7 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 8 6 -1.</_><_>7 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 6 -1.</_><_>7 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 10 -1.</_><_>7 5 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 11 4 -1.</_><_>7 2 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 9 -1.</_><_>7 4 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 8 -1.</_><_>7 5 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 10 -1.</_><_>7 6 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 11 9 -1.</_><_>7 4 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 10 2 -1.</_><_>7 3 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 3 16 18 -1.</_><_>7 12 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 2 1 -1.</_><_>8 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 2 2 -1.</_><_>7 4 1 1 2.</_><_>8 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 4 8 -1.</_><_>7 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 1 8 -1.</_><_>7 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 9 16 -1.</_><_>7 14 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 10 16 -1.</_><_>7 14 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 4 2 -1.</_><_>7 7 2 1 2.</_><_>9 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 3 9 -1.</_><_>7 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 1 6 -1.</_><_>7 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 10 6 -1.</_><_>7 8 5 3 2.</_><_>12 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 9 6 -1.</_><_>7 10 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 17 12 -1.</_><_>7 12 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 2 2 -1.</_><_>7 9 1 1 2.</_><_>8 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 2 6 -1.</_><_>7 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 3 6 -1.</_><_>7 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 3 6 -1.</_><_>7 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 4 6 -1.</_><_>7 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 14 6 -1.</_><_>7 11 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 4 4 -1.</_><_>7 10 2 2 2.</_><_>9 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 8 4 -1.</_><_>7 10 4 2 2.</_><_>11 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 5 6 -1.</_><_>7 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 4 1 -1.</_><_>9 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 10 6 -1.</_><_>7 11 5 3 2.</_><_>12 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 1 4 -1.</_><_>7 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 3 9 -1.</_><_>8 12 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 6 4 -1.</_><_>7 12 3 2 2.</_><_>10 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 6 6 -1.</_><_>7 14 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 2 2 -1.</_><_>7 13 1 1 2.</_><_>8 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 6 2 -1.</_><_>7 13 3 1 2.</_><_>10 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 6 6 -1.</_><_>7 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 4 6 -1.</_><_>7 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 6 4 -1.</_><_>7 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 6 4 -1.</_><_>7 16 3 2 2.</_><_>10 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 15 5 -1.</_><_>12 16 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 11 3 -1.</_><_>7 17 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 5 6 -1.</_><_>7 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 8 2 -1.</_><_>7 18 4 1 2.</_><_>11 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 7 6 -1.</_><_>7 20 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 8 6 -1.</_><_>7 20 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 9 4 -1.</_><_>7 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 19 12 4 -1.</_><_>7 21 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 2 2 -1.</_><_>7 20 1 1 2.</_><_>8 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 6 2 -1.</_><_>9 20 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 5 3 -1.</_><_>7 21 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 10 4 -1.</_><_>7 22 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 8 2 -1.</_><_>7 23 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 6 3 -1.</_><_>10 0 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 4 -1.</_><_>11 0 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 8 2 -1.</_><_>8 0 4 1 2.</_><_>12 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 6 9 -1.</_><_>8 3 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 2 2 -1.</_><_>8 1 1 1 2.</_><_>9 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 8 12 -1.</_><_>8 5 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 15 7 -1.</_><_>13 2 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 15 12 -1.</_><_>13 2 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 7 9 -1.</_><_>8 5 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 12 5 -1.</_><_>12 3 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 6 12 -1.</_><_>8 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 9 6 -1.</_><_>8 5 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 14 2 -1.</_><_>8 4 7 1 2.</_><_>15 5 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 9 3 -1.</_><_>8 5 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 4 2 -1.</_><_>8 5 2 1 2.</_><_>10 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 3 3 -1.</_><_>8 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 6 4 -1.</_><_>8 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 8 18 -1.</_><_>8 14 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 7 4 -1.</_><_>8 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 8 4 -1.</_><_>8 7 4 2 2.</_><_>12 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 16 17 -1.</_><_>16 7 8 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 1 6 -1.</_><_>8 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 1 6 -1.</_><_>8 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 2 4 -1.</_><_>8 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 3 6 -1.</_><_>8 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 4 6 -1.</_><_>8 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 6 6 -1.</_><_>8 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 13 6 -1.</_><_>8 10 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 2 2 -1.</_><_>8 9 1 1 2.</_><_>9 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 6 -1.</_><_>8 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 9 -1.</_><_>8 12 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 8 2 -1.</_><_>8 9 4 1 2.</_><_>12 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 6 -1.</_><_>8 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 10 6 -1.</_><_>8 10 5 3 2.</_><_>13 13 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 7 6 -1.</_><_>8 12 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 7 12 -1.</_><_>8 14 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 8 12 -1.</_><_>8 14 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 2 2 -1.</_><_>8 11 1 1 2.</_><_>9 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 3 9 -1.</_><_>9 11 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 2 -1.</_><_>10 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 6 -1.</_><_>8 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 8 4 -1.</_><_>8 11 4 2 2.</_><_>12 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 8 6 -1.</_><_>8 11 4 3 2.</_><_>12 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 5 6 -1.</_><_>8 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 16 8 -1.</_><_>8 11 8 4 2.</_><_>16 15 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 15 3 -1.</_><_>8 12 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 8 4 -1.</_><_>8 12 4 2 2.</_><_>12 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 4 -1.</_><_>8 12 5 2 2.</_><_>13 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 2 6 -1.</_><_>8 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 4 4 -1.</_><_>8 13 2 2 2.</_><_>10 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 7 9 -1.</_><_>8 16 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 3 9 -1.</_><_>8 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 10 4 -1.</_><_>8 14 5 2 2.</_><_>13 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 6 6 -1.</_><_>8 16 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 9 9 -1.</_><_>8 17 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 7 9 -1.</_><_>8 18 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 8 9 -1.</_><_>8 18 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 4 4 -1.</_><_>8 16 2 2 2.</_><_>10 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 5 6 -1.</_><_>8 18 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 13 8 -1.</_><_>8 20 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 17 8 2 -1.</_><_>8 17 4 1 2.</_><_>12 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 6 6 -1.</_><_>8 20 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 9 6 -1.</_><_>8 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 19 7 4 -1.</_><_>8 21 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 10 4 -1.</_><_>8 22 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 3 3 -1.</_><_>8 22 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 2 2 -1.</_><_>8 22 1 1 2.</_><_>9 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 6 2 -1.</_><_>8 22 3 1 2.</_><_>11 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 11 2 -1.</_><_>8 23 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 5 -1.</_><_>11 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 6 2 -1.</_><_>9 0 3 1 2.</_><_>12 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 9 4 -1.</_><_>12 0 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 24 -1.</_><_>9 12 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 12 13 -1.</_><_>13 0 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 5 10 -1.</_><_>9 5 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 15 -1.</_><_>14 0 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 23 -1.</_><_>14 0 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 7 6 -1.</_><_>9 2 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 6 2 -1.</_><_>9 1 3 1 2.</_><_>12 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 8 3 -1.</_><_>9 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 8 12 -1.</_><_>9 5 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 7 14 -1.</_><_>9 9 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 9 15 -1.</_><_>9 7 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 4 16 -1.</_><_>11 3 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 2 6 -1.</_><_>9 6 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 14 8 -1.</_><_>9 4 7 4 2.</_><_>16 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 4 2 -1.</_><_>9 5 2 1 2.</_><_>11 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 3 3 -1.</_><_>9 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 14 6 -1.</_><_>9 5 7 3 2.</_><_>16 8 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 1 18 -1.</_><_>9 15 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 4 4 -1.</_><_>9 6 2 2 2.</_><_>11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 2 6 -1.</_><_>9 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 6 2 -1.</_><_>9 6 3 1 2.</_><_>12 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 7 2 -1.</_><_>9 7 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 3 1 -1.</_><_>10 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 2 -1.</_><_>9 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 4 4 -1.</_><_>9 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 12 3 -1.</_><_>15 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 7 3 -1.</_><_>9 8 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 14 14 -1.</_><_>9 7 7 7 2.</_><_>16 14 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 2 -1.</_><_>9 8 1 1 2.</_><_>10 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 4 -1.</_><_>9 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 6 -1.</_><_>9 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 4 13 -1.</_><_>11 8 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 3 4 -1.</_><_>9 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 2 -1.</_><_>9 9 1 1 2.</_><_>10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 4 -1.</_><_>9 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 4 4 -1.</_><_>9 9 2 2 2.</_><_>11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 3 4 -1.</_><_>9 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 3 6 -1.</_><_>9 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 4 4 -1.</_><_>9 10 2 2 2.</_><_>11 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 3 6 -1.</_><_>9 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 15 5 -1.</_><_>14 10 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 15 9 -1.</_><_>14 10 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 15 14 -1.</_><_>9 17 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 4 4 -1.</_><_>9 11 2 2 2.</_><_>11 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 6 6 -1.</_><_>9 13 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 5 9 -1.</_><_>9 15 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 6 9 -1.</_><_>9 15 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 15 4 -1.</_><_>9 14 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 1 6 -1.</_><_>9 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 6 1 -1.</_><_>11 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 2 2 -1.</_><_>9 14 1 1 2.</_><_>10 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 4 6 -1.</_><_>9 14 2 3 2.</_><_>11 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 6 4 -1.</_><_>9 14 3 2 2.</_><_>12 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 5 3 -1.</_><_>9 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 7 4 -1.</_><_>9 16 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 3 1 -1.</_><_>10 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 11 3 -1.</_><_>9 16 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 3 6 -1.</_><_>9 19 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 4 4 -1.</_><_>9 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 5 8 -1.</_><_>9 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 14 2 -1.</_><_>16 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 8 6 -1.</_><_>9 20 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 6 4 -1.</_><_>9 18 3 2 2.</_><_>12 20 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 19 3 1 -1.</_><_>10 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 7 4 -1.</_><_>9 22 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 2 2 -1.</_><_>9 21 1 1 2.</_><_>10 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 2 2 -1.</_><_>10 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 2 -1.</_><_>10 0 2 1 2.</_><_>12 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 4 -1.</_><_>10 0 2 2 2.</_><_>12 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 8 4 -1.</_><_>10 0 4 2 2.</_><_>14 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 5 9 -1.</_><_>10 3 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 10 24 -1.</_><_>15 0 5 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 6 6 -1.</_><_>10 2 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 14 1 -1.</_><_>17 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 12 15 -1.</_><_>10 5 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 4 4 -1.</_><_>10 1 2 2 2.</_><_>12 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 4 18 -1.</_><_>10 7 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 6 -1.</_><_>10 2 6 3 2.</_><_>16 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 8 -1.</_><_>10 2 6 4 2.</_><_>16 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 14 6 -1.</_><_>10 2 7 3 2.</_><_>17 5 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 3 6 17 -1.</_><_>13 3 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 6 4 -1.</_><_>10 4 3 2 2.</_><_>13 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 3 3 -1.</_><_>10 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 4 2 -1.</_><_>10 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 12 16 -1.</_><_>10 5 6 8 2.</_><_>16 13 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 2 4 -1.</_><_>10 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 3 4 -1.</_><_>10 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 4 2 -1.</_><_>10 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 2 2 -1.</_><_>10 7 1 1 2.</_><_>11 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 1 4 -1.</_><_>10 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 3 4 -1.</_><_>10 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 4 6 -1.</_><_>10 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 2 6 -1.</_><_>10 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 6 10 -1.</_><_>10 8 3 5 2.</_><_>13 13 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 5 3 -1.</_><_>10 9 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 5 4 -1.</_><_>10 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 3 1 -1.</_><_>11 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 2 -1.</_><_>10 9 1 1 2.</_><_>11 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 6 -1.</_><_>10 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 3 4 -1.</_><_>10 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 4 3 -1.</_><_>10 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 5 4 -1.</_><_>10 11 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 4 -1.</_><_>10 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 8 -1.</_><_>10 10 2 4 2.</_><_>12 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 14 8 -1.</_><_>17 10 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 8 6 -1.</_><_>10 12 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 4 -1.</_><_>10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 6 -1.</_><_>10 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 4 4 -1.</_><_>10 11 2 2 2.</_><_>12 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 12 -1.</_><_>10 15 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 4 8 -1.</_><_>10 11 2 4 2.</_><_>12 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 6 -1.</_><_>10 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 5 6 -1.</_><_>10 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 2 6 -1.</_><_>10 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 3 4 -1.</_><_>10 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 3 6 -1.</_><_>10 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 8 4 -1.</_><_>10 12 4 2 2.</_><_>14 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 3 1 -1.</_><_>11 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 2 2 -1.</_><_>10 13 1 1 2.</_><_>11 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 1 6 -1.</_><_>10 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 2 6 -1.</_><_>10 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 3 6 -1.</_><_>10 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 4 -1.</_><_>10 14 2 2 2.</_><_>12 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 12 7 -1.</_><_>14 14 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 4 4 -1.</_><_>10 15 2 2 2.</_><_>12 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 4 3 -1.</_><_>10 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 4 3 -1.</_><_>10 17 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 14 4 -1.</_><_>17 16 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 2 2 -1.</_><_>10 17 1 1 2.</_><_>11 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 1 4 -1.</_><_>10 19 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 3 6 -1.</_><_>10 20 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 3 1 -1.</_><_>11 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 4 -1.</_><_>10 18 2 2 2.</_><_>12 20 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 5 6 -1.</_><_>10 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 4 4 -1.</_><_>10 20 2 2 2.</_><_>12 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 6 2 -1.</_><_>10 22 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 22 6 2 -1.</_><_>10 22 3 1 2.</_><_>13 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 2 3 -1.</_><_>11 2 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 7 12 -1.</_><_>11 6 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 2 8 -1.</_><_>11 3 1 4 2.</_><_>12 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 8 19 -1.</_><_>15 3 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 4 2 -1.</_><_>11 4 2 1 2.</_><_>13 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 8 10 -1.</_><_>11 4 4 5 2.</_><_>15 9 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 4 20 -1.</_><_>11 14 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 3 13 -1.</_><_>12 5 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 2 4 -1.</_><_>11 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 8 -1.</_><_>11 6 1 4 2.</_><_>12 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 2 -1.</_><_>11 7 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 6 2 -1.</_><_>11 6 3 1 2.</_><_>14 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 3 4 -1.</_><_>11 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 2 2 -1.</_><_>11 7 1 1 2.</_><_>12 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 4 -1.</_><_>11 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 2 4 -1.</_><_>11 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 2 6 -1.</_><_>11 9 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 12 16 -1.</_><_>11 7 6 8 2.</_><_>17 15 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 1 -1.</_><_>12 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 1 4 -1.</_><_>11 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 4 -1.</_><_>11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 6 -1.</_><_>11 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 12 -1.</_><_>11 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 1 2 -1.</_><_>11 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 1 -1.</_><_>12 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 1 6 -1.</_><_>11 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 1 -1.</_><_>13 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 6 -1.</_><_>11 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 9 -1.</_><_>11 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 6 -1.</_><_>11 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 4 4 -1.</_><_>11 10 2 2 2.</_><_>13 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 12 -1.</_><_>11 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 4 8 -1.</_><_>11 10 2 4 2.</_><_>13 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 4 -1.</_><_>11 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 6 -1.</_><_>11 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 4 6 -1.</_><_>11 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 5 6 -1.</_><_>11 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 6 -1.</_><_>11 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 3 4 -1.</_><_>11 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 2 -1.</_><_>11 12 1 1 2.</_><_>12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 8 -1.</_><_>11 12 1 4 2.</_><_>12 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 4 2 -1.</_><_>13 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 4 3 -1.</_><_>13 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 2 2 -1.</_><_>11 13 1 1 2.</_><_>12 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 4 4 -1.</_><_>11 13 2 2 2.</_><_>13 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 4 10 -1.</_><_>11 13 2 5 2.</_><_>13 18 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 12 8 -1.</_><_>11 13 6 4 2.</_><_>17 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 2 6 -1.</_><_>11 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 3 9 -1.</_><_>11 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 8 4 -1.</_><_>11 16 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 3 1 -1.</_><_>12 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 1 8 -1.</_><_>11 19 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 2 2 -1.</_><_>11 16 1 1 2.</_><_>12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 12 4 -1.</_><_>17 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 3 1 -1.</_><_>12 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 2 2 -1.</_><_>11 17 1 1 2.</_><_>12 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 4 4 -1.</_><_>11 17 2 2 2.</_><_>13 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 9 1 -1.</_><_>14 17 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 8 4 -1.</_><_>11 20 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 2 2 -1.</_><_>11 19 1 1 2.</_><_>12 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 22 2 2 -1.</_><_>11 22 1 1 2.</_><_>12 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 22 6 1 -1.</_><_>13 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 4 2 -1.</_><_>12 0 2 1 2.</_><_>14 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 2 -1.</_><_>16 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 5 -1.</_><_>16 0 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 10 15 -1.</_><_>17 0 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 12 4 -1.</_><_>12 0 6 2 2.</_><_>18 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 4 19 -1.</_><_>14 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 3 2 -1.</_><_>12 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 6 12 -1.</_><_>12 1 3 6 2.</_><_>15 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 9 10 -1.</_><_>15 1 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 19 -1.</_><_>16 1 4 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 8 -1.</_><_>12 5 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 2 8 -1.</_><_>12 2 1 4 2.</_><_>13 6 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 10 4 -1.</_><_>12 2 5 2 2.</_><_>17 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 10 9 -1.</_><_>17 2 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 3 6 1 -1.</_><_>14 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 4 -1.</_><_>16 4 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 8 -1.</_><_>16 4 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 11 -1.</_><_>16 4 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 16 -1.</_><_>16 4 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 8 6 -1.</_><_>12 6 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 10 6 -1.</_><_>12 6 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 1 4 -1.</_><_>12 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 9 4 -1.</_><_>15 5 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 12 11 -1.</_><_>16 5 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 2 2 -1.</_><_>12 6 1 1 2.</_><_>13 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 2 14 -1.</_><_>13 6 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 2 6 -1.</_><_>12 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 7 10 -1.</_><_>12 11 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 4 6 -1.</_><_>12 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 6 -1.</_><_>16 7 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 9 -1.</_><_>12 10 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 4 -1.</_><_>12 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 3 6 -1.</_><_>12 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 12 6 -1.</_><_>12 8 6 3 2.</_><_>18 11 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 6 14 -1.</_><_>12 15 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 2 -1.</_><_>12 9 1 1 2.</_><_>13 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 1 12 -1.</_><_>12 13 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 6 -1.</_><_>12 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 3 4 -1.</_><_>12 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 3 6 -1.</_><_>12 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 6 9 -1.</_><_>12 12 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 2 -1.</_><_>12 10 1 1 2.</_><_>13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 1 4 -1.</_><_>12 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 6 -1.</_><_>12 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 12 -1.</_><_>12 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 3 6 -1.</_><_>12 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 3 12 -1.</_><_>12 14 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 2 2 -1.</_><_>12 11 1 1 2.</_><_>13 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 3 6 -1.</_><_>12 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 6 4 -1.</_><_>12 11 3 2 2.</_><_>15 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 6 5 -1.</_><_>15 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 12 8 -1.</_><_>16 11 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 2 2 -1.</_><_>12 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 2 4 -1.</_><_>12 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 3 4 -1.</_><_>12 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 12 2 -1.</_><_>16 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 4 6 -1.</_><_>12 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 4 4 -1.</_><_>12 13 2 2 2.</_><_>14 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 3 6 -1.</_><_>12 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 12 6 -1.</_><_>16 14 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 2 -1.</_><_>12 15 1 1 2.</_><_>13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 6 2 -1.</_><_>14 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 3 4 -1.</_><_>12 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 10 6 -1.</_><_>12 15 5 3 2.</_><_>17 18 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 10 8 -1.</_><_>12 15 5 4 2.</_><_>17 19 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 12 4 -1.</_><_>18 15 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 6 1 -1.</_><_>14 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 6 2 -1.</_><_>14 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 2 2 -1.</_><_>12 17 1 1 2.</_><_>13 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 12 1 -1.</_><_>18 17 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 12 2 -1.</_><_>18 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 3 1 -1.</_><_>13 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 2 2 -1.</_><_>12 18 1 1 2.</_><_>13 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 19 7 2 -1.</_><_>12 20 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 3 1 -1.</_><_>13 22 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 6 1 -1.</_><_>14 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 7 -1.</_><_>15 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 20 -1.</_><_>13 0 2 10 2.</_><_>15 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 6 2 -1.</_><_>13 0 3 1 2.</_><_>16 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 8 8 -1.</_><_>13 0 4 4 2.</_><_>17 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 1 14 -1.</_><_>13 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 9 9 -1.</_><_>16 1 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 6 18 -1.</_><_>13 1 3 9 2.</_><_>16 10 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 6 10 -1.</_><_>16 1 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 10 8 -1.</_><_>13 2 5 4 2.</_><_>18 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 10 10 -1.</_><_>13 2 5 5 2.</_><_>18 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 2 3 -1.</_><_>13 4 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 4 2 -1.</_><_>13 3 2 1 2.</_><_>15 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 8 8 -1.</_><_>13 3 4 4 2.</_><_>17 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 11 2 -1.</_><_>13 4 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 4 11 20 -1.</_><_>13 14 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 2 12 -1.</_><_>13 9 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 1 6 -1.</_><_>13 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 1 2 -1.</_><_>13 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 4 2 -1.</_><_>13 8 2 1 2.</_><_>15 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 2 6 -1.</_><_>13 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 4 4 -1.</_><_>13 8 2 2 2.</_><_>15 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 2 -1.</_><_>13 9 1 1 2.</_><_>14 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 1 8 -1.</_><_>13 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 4 -1.</_><_>13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 3 4 -1.</_><_>13 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 4 6 -1.</_><_>13 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 5 14 -1.</_><_>13 16 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 2 -1.</_><_>13 10 1 1 2.</_><_>14 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 6 -1.</_><_>13 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 4 6 -1.</_><_>13 10 2 3 2.</_><_>15 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 4 4 -1.</_><_>13 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 5 6 -1.</_><_>13 13 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 6 1 -1.</_><_>16 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 4 3 -1.</_><_>13 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 4 6 -1.</_><_>13 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 4 1 -1.</_><_>15 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 4 -1.</_><_>13 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 6 -1.</_><_>13 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 6 1 -1.</_><_>16 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 4 6 -1.</_><_>13 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 8 8 -1.</_><_>13 12 4 4 2.</_><_>17 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 5 4 -1.</_><_>13 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 2 6 -1.</_><_>13 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 4 6 -1.</_><_>13 13 2 3 2.</_><_>15 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 2 2 -1.</_><_>13 14 1 1 2.</_><_>14 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 3 4 -1.</_><_>13 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 10 8 -1.</_><_>13 14 5 4 2.</_><_>18 18 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 4 3 -1.</_><_>13 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 16 2 2 -1.</_><_>13 16 1 1 2.</_><_>14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 4 3 -1.</_><_>13 18 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 2 2 -1.</_><_>13 18 1 1 2.</_><_>14 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 6 5 -1.</_><_>15 18 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 10 6 -1.</_><_>13 18 5 3 2.</_><_>18 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 20 6 3 -1.</_><_>15 20 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 2 2 -1.</_><_>14 0 1 1 2.</_><_>15 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 10 -1.</_><_>16 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 8 6 -1.</_><_>14 0 4 3 2.</_><_>18 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 1 -1.</_><_>19 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 5 4 -1.</_><_>14 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 8 -1.</_><_>14 0 5 4 2.</_><_>19 4 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 3 20 -1.</_><_>15 1 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 6 3 -1.</_><_>16 3 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 7 9 -1.</_><_>14 6 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 3 3 -1.</_><_>14 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 8 16 -1.</_><_>14 5 4 8 2.</_><_>18 13 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 10 6 -1.</_><_>19 5 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 9 6 -1.</_><_>14 7 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 10 9 -1.</_><_>14 8 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 2 3 -1.</_><_>14 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 9 6 -1.</_><_>17 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 2 2 -1.</_><_>14 7 1 1 2.</_><_>15 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 9 14 -1.</_><_>17 7 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 1 6 -1.</_><_>14 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 13 -1.</_><_>15 9 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 9 14 -1.</_><_>17 9 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 1 8 -1.</_><_>14 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 4 -1.</_><_>14 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 6 -1.</_><_>14 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 4 6 -1.</_><_>14 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 4 4 -1.</_><_>14 12 2 2 2.</_><_>16 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 6 11 -1.</_><_>16 12 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 3 6 -1.</_><_>14 15 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 8 8 -1.</_><_>14 13 4 4 2.</_><_>18 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 3 1 -1.</_><_>15 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 2 2 -1.</_><_>14 15 1 1 2.</_><_>15 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 2 6 -1.</_><_>14 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 10 1 -1.</_><_>19 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 1 2 -1.</_><_>14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 2 3 -1.</_><_>14 17 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 9 5 -1.</_><_>17 17 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 18 9 5 -1.</_><_>17 18 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 19 4 3 -1.</_><_>14 20 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 20 3 4 -1.</_><_>14 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 20 6 4 -1.</_><_>14 22 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 21 6 3 -1.</_><_>16 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 2 2 -1.</_><_>14 22 1 1 2.</_><_>15 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 10 2 -1.</_><_>14 23 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 23 10 1 -1.</_><_>19 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 2 -1.</_><_>15 0 3 1 2.</_><_>18 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 4 12 -1.</_><_>15 4 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 8 3 -1.</_><_>15 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 9 16 -1.</_><_>18 1 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 8 14 -1.</_><_>19 1 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 6 10 -1.</_><_>15 2 3 5 2.</_><_>18 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 6 14 -1.</_><_>15 2 3 7 2.</_><_>18 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 4 3 -1.</_><_>15 3 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 4 12 -1.</_><_>15 6 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 6 6 -1.</_><_>15 3 3 3 2.</_><_>18 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 9 14 -1.</_><_>18 3 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 3 5 -1.</_><_>16 4 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 9 -1.</_><_>18 4 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 11 -1.</_><_>18 4 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 8 6 -1.</_><_>15 6 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 9 15 -1.</_><_>18 6 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 2 4 -1.</_><_>15 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 4 16 -1.</_><_>15 15 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 2 6 -1.</_><_>15 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 9 12 -1.</_><_>18 8 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 3 11 -1.</_><_>16 9 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 2 4 -1.</_><_>15 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 9 11 -1.</_><_>18 9 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 2 2 -1.</_><_>15 10 1 1 2.</_><_>16 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 3 6 -1.</_><_>15 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 9 12 -1.</_><_>18 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 2 6 -1.</_><_>15 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 2 2 -1.</_><_>15 12 1 1 2.</_><_>16 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 1 4 -1.</_><_>15 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 6 1 -1.</_><_>17 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 2 2 -1.</_><_>15 13 1 1 2.</_><_>16 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 4 -1.</_><_>18 13 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 2 2 -1.</_><_>15 14 1 1 2.</_><_>16 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 1 2 -1.</_><_>15 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 2 2 -1.</_><_>15 15 1 1 2.</_><_>16 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 3 4 -1.</_><_>16 15 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 9 9 -1.</_><_>18 15 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 17 6 2 -1.</_><_>15 17 3 1 2.</_><_>18 18 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 18 6 4 -1.</_><_>17 18 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 20 2 2 -1.</_><_>15 20 1 1 2.</_><_>16 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 20 6 4 -1.</_><_>17 20 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 9 2 -1.</_><_>15 22 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 2 2 -1.</_><_>15 22 1 1 2.</_><_>16 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 8 2 -1.</_><_>15 23 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 9 2 -1.</_><_>15 23 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 3 20 -1.</_><_>17 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 8 16 -1.</_><_>16 0 4 8 2.</_><_>20 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 4 2 -1.</_><_>18 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 6 13 -1.</_><_>18 1 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 8 14 -1.</_><_>20 2 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 2 2 -1.</_><_>16 3 1 1 2.</_><_>17 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 6 4 -1.</_><_>16 3 3 2 2.</_><_>19 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 6 8 -1.</_><_>16 3 3 4 2.</_><_>19 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 6 12 -1.</_><_>16 3 3 6 2.</_><_>19 9 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 3 3 -1.</_><_>16 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 3 6 -1.</_><_>16 8 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 7 6 14 -1.</_><_>16 7 3 7 2.</_><_>19 14 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 2 2 -1.</_><_>16 8 1 1 2.</_><_>17 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 6 11 -1.</_><_>19 8 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 4 4 -1.</_><_>16 9 2 2 2.</_><_>18 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 8 9 -1.</_><_>20 9 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 8 12 -1.</_><_>20 9 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 3 13 -1.</_><_>17 10 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 4 4 -1.</_><_>16 10 2 2 2.</_><_>18 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 2 2 -1.</_><_>16 11 1 1 2.</_><_>17 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 6 3 -1.</_><_>18 11 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 12 8 3 -1.</_><_>20 12 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 15 2 2 -1.</_><_>16 15 1 1 2.</_><_>17 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 20 2 2 -1.</_><_>16 20 1 1 2.</_><_>17 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 2 2 -1.</_><_>16 21 1 1 2.</_><_>17 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 8 2 -1.</_><_>20 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 2 2 -1.</_><_>17 0 1 1 2.</_><_>18 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 4 13 -1.</_><_>19 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 6 6 -1.</_><_>17 0 3 3 2.</_><_>20 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 6 12 -1.</_><_>17 0 3 6 2.</_><_>20 6 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 5 4 -1.</_><_>17 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 2 21 -1.</_><_>17 8 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 4 16 -1.</_><_>17 9 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 6 1 -1.</_><_>20 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 6 10 -1.</_><_>17 2 3 5 2.</_><_>20 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 4 12 -1.</_><_>17 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 2 12 -1.</_><_>17 3 1 6 2.</_><_>18 9 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 2 2 -1.</_><_>17 4 1 1 2.</_><_>18 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 5 2 2 -1.</_><_>17 5 1 1 2.</_><_>18 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 5 2 3 -1.</_><_>17 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 5 5 3 -1.</_><_>17 6 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 6 6 -1.</_><_>17 8 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 7 1 6 -1.</_><_>17 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 7 3 5 -1.</_><_>18 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 8 4 8 -1.</_><_>17 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 3 13 -1.</_><_>18 10 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 2 2 -1.</_><_>17 11 1 1 2.</_><_>18 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 2 6 -1.</_><_>17 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 13 3 4 -1.</_><_>18 13 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 20 3 3 -1.</_><_>18 20 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 21 2 2 -1.</_><_>17 21 1 1 2.</_><_>18 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 4 -1.</_><_>21 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 16 -1.</_><_>18 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 2 2 -1.</_><_>18 1 1 1 2.</_><_>19 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 5 2 -1.</_><_>18 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 2 2 -1.</_><_>18 2 1 1 2.</_><_>19 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 6 15 -1.</_><_>20 2 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 15 -1.</_><_>20 3 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 21 -1.</_><_>20 3 2 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 2 2 -1.</_><_>18 4 1 1 2.</_><_>19 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 3 12 -1.</_><_>18 10 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 2 2 -1.</_><_>18 5 1 1 2.</_><_>19 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 4 6 -1.</_><_>18 5 2 3 2.</_><_>20 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 6 14 -1.</_><_>20 5 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 7 -1.</_><_>21 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 1 14 -1.</_><_>18 16 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 4 8 -1.</_><_>18 11 2 4 2.</_><_>20 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 6 12 -1.</_><_>18 11 3 6 2.</_><_>21 17 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 6 4 -1.</_><_>20 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 6 12 -1.</_><_>18 12 3 6 2.</_><_>21 18 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 2 2 -1.</_><_>18 14 1 1 2.</_><_>19 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 18 6 6 -1.</_><_>20 18 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 6 3 -1.</_><_>21 21 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 1 2 -1.</_><_>19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 2 2 -1.</_><_>19 0 1 1 2.</_><_>20 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 4 17 -1.</_><_>21 1 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 4 2 2 -1.</_><_>19 4 1 1 2.</_><_>20 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 2 2 -1.</_><_>19 5 1 1 2.</_><_>20 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 6 4 16 -1.</_><_>21 6 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 9 2 2 -1.</_><_>19 9 1 1 2.</_><_>20 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 11 2 4 -1.</_><_>19 11 1 2 2.</_><_>20 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 14 3 7 -1.</_><_>20 14 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 14 3 8 -1.</_><_>19 18 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 20 3 2 -1.</_><_>19 21 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 2 2 -1.</_><_>20 0 1 1 2.</_><_>21 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>22 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 5 -1.</_><_>22 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 3 6 -1.</_><_>20 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 1 3 -1.</_><_>20 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 2 7 -1.</_><_>21 1 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 4 4 -1.</_><_>22 1 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 4 5 -1.</_><_>22 1 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 3 6 -1.</_><_>21 2 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 4 5 -1.</_><_>22 2 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 3 3 -1.</_><_>21 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 3 -1.</_><_>22 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 6 4 7 -1.</_><_>22 6 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 1 8 -1.</_><_>20 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 8 2 2 -1.</_><_>20 8 1 1 2.</_><_>21 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 2 2 -1.</_><_>20 19 1 1 2.</_><_>21 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 4 3 -1.</_><_>22 20 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 21 4 3 -1.</_><_>22 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 4 2 -1.</_><_>22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 2 1 -1.</_><_>22 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 3 8 -1.</_><_>21 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 1 2 2 -1.</_><_>21 1 1 1 2.</_><_>22 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 2 4 -1.</_><_>21 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 3 2 2 -1.</_><_>21 3 1 1 2.</_><_>22 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 3 1 -1.</_><_>22 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 2 2 -1.</_><_>21 6 1 1 2.</_><_>22 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 3 16 -1.</_><_>22 6 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 7 3 10 -1.</_><_>21 12 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 8 3 2 -1.</_><_>22 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 8 3 8 -1.</_><_>21 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 10 2 4 -1.</_><_>22 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 11 2 2 -1.</_><_>22 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 3 1 -1.</_><_>22 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 16 2 8 -1.</_><_>21 20 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 19 3 1 -1.</_><_>22 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 19 2 2 -1.</_><_>21 19 1 1 2.</_><_>22 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 2 -1.</_><_>22 0 1 1 2.</_><_>23 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 8 -1.</_><_>22 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 10 -1.</_><_>22 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 18 -1.</_><_>22 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 2 2 2 -1.</_><_>22 2 1 1 2.</_><_>23 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 3 2 4 -1.</_><_>22 3 1 2 2.</_><_>23 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 4 -1.</_><_>23 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 20 -1.</_><_>22 4 1 10 2.</_><_>23 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 4 -1.</_><_>23 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 7 2 2 -1.</_><_>22 7 1 1 2.</_><_>23 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 7 2 11 -1.</_><_>23 7 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 8 2 6 -1.</_><_>22 8 1 3 2.</_><_>23 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 9 2 8 -1.</_><_>22 9 1 4 2.</_><_>23 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 9 2 10 -1.</_><_>23 9 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 2 6 -1.</_><_>23 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 6 -1.</_><_>23 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 20 -1.</_><_>23 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 5 1 12 -1.</_><_>23 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 5 1 16 -1.</_><_>23 13 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 7 1 12 -1.</_><_>23 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 18 1 6 -1.</_><_>23 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 21 1 2 -1.</_><_>23 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
