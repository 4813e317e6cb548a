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
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.6864011</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 602 -0.10495843</internalNodes>
          <leafValues>0.7217988 -0.6918138</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.13943046</internalNodes>
          <leafValues>-0.5413645 0.54202366</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.07600412</internalNodes>
          <leafValues>-0.42375553 0.4072547</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.0043450566</internalNodes>
          <leafValues>-0.7402763 0.1272909</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.034794897</internalNodes>
          <leafValues>-0.22754239 0.3867914</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.006734848</internalNodes>
          <leafValues>0.11663794 -0.6099911</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.00947001</internalNodes>
          <leafValues>0.08119626 -0.7397156</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.048333883</internalNodes>
          <leafValues>-0.16555636 0.4357806</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.31167224</internalNodes>
          <leafValues>-0.077401794 0.77700955</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.0740847</internalNodes>
          <leafValues>-0.08959416 0.6369551</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0030763822</internalNodes>
          <leafValues>-0.69889617 0.10064505</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.000688585</internalNodes>
          <leafValues>0.1876875 -0.2924018</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.23581088</internalNodes>
          <leafValues>-0.08283027 0.8203333</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.329767</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 62 0.11212345</internalNodes>
          <leafValues>-0.6176376 0.6299392</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.06297445</internalNodes>
          <leafValues>0.39513928 -0.5482857</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.14415339</internalNodes>
          <leafValues>-0.29523578 0.40260956</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.004850612</internalNodes>
          <leafValues>-0.8621229 0.11421877</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 -0.03384745</internalNodes>
          <leafValues>0.44798777 -0.20258331</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.005440321</internalNodes>
          <leafValues>-0.7255636 0.08531567</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.005657782</internalNodes>
          <leafValues>-0.75796413 0.074641734</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.15254636</internalNodes>
          <leafValues>0.4547817 -0.14268354</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.029371846</internalNodes>
          <leafValues>-0.20540272 0.31894565</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.0073990826</internalNodes>
          <leafValues>0.081486896 -0.82446826</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0027878021</internalNodes>
          <leafValues>0.20020533 -0.25630328</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.016374849</internalNodes>
          <leafValues>-0.14629908 0.43626952</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.004819198</internalNodes>
          <leafValues>-0.8084732 0.060994074</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.051324986</internalNodes>
          <leafValues>-0.14074202 0.31011933</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.019942682</internalNodes>
          <leafValues>-0.11613324 0.46173072</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.4767226</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 62 0.18072072</internalNodes>
          <leafValues>-0.42969188 0.58690643</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.16724159</internalNodes>
          <leafValues>-0.4323014 0.43378416</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.0052604815</internalNodes>
          <leafValues>0.32847926 -0.33323336</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.0030653235</internalNodes>
          <leafValues>0.28883013 -0.30814782</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.030056994</internalNodes>
          <leafValues>0.39094552 -0.20455223</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.0073357373</internalNodes>
          <leafValues>-0.63462824 0.15833734</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.057183824</internalNodes>
          <leafValues>0.28766564 -0.21398103</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.032646783</internalNodes>
          <leafValues>-0.1412083 0.37093717</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.017339742</internalNodes>
          <leafValues>-0.1391202 0.35596678</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.0046363594</internalNodes>
          <leafValues>-0.79868233 0.065154366</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.010470466</internalNodes>
          <leafValues>-0.5548011 0.077215075</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.010974426</internalNodes>
          <leafValues>0.37425703 -0.12673149</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.013907549</internalNodes>
          <leafValues>0.31737182 -0.17074202</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.0015968718</internalNodes>
          <leafValues>0.18542749 -0.26272792</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.008586485</internalNodes>
          <leafValues>-0.5998673 0.10141645</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.2031928</internalNodes>
          <leafValues>0.7411733 -0.0731903</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.15324397</internalNodes>
          <leafValues>-0.1588001 0.2746507</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0054233363</internalNodes>
          <leafValues>0.08411177 -0.494301</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.007502339</internalNodes>
          <leafValues>-0.62343943 0.057279404</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.021772293</internalNodes>
          <leafValues>-0.10454636 0.36992842</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.34153837</internalNodes>
          <leafValues>-0.046616632 0.7033282</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.0011029165</internalNodes>
          <leafValues>0.18164806 -0.32630315</leafValues></_>
        <_>
          <internalNodes>0 -1 992 0.0029673206</internalNodes>
          <leafValues>0.03988196 -0.7339818</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0076533025</internalNodes>
          <leafValues>-0.86389774 0.033008873</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.013996689</internalNodes>
          <leafValues>-0.08635828 0.49677393</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.042306162</internalNodes>
          <leafValues>-0.14415146 0.23768023</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.058136053</internalNodes>
          <leafValues>0.37434736 -0.0983079</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 0.0011084046</internalNodes>
          <leafValues>-0.12959997 0.27789083</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.4763315</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 395 0.12105644</internalNodes>
          <leafValues>-0.51030743 0.3866846</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.17331246</internalNodes>
          <leafValues>-0.4625805 0.3340842</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.003652169</internalNodes>
          <leafValues>0.21053052 -0.45117652</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.006883638</internalNodes>
          <leafValues>0.11398 -0.5751698</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.000703003</internalNodes>
          <leafValues>0.18031506 -0.32498285</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.036882203</internalNodes>
          <leafValues>-0.2090024 0.29055572</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 0.048666075</internalNodes>
          <leafValues>-0.13349766 0.5535963</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.004539627</internalNodes>
          <leafValues>-0.3704657 0.17480095</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.3424149</internalNodes>
          <leafValues>-0.10427763 0.5039389</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.007469738</internalNodes>
          <leafValues>-0.17630929 0.27763897</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.007761118</internalNodes>
          <leafValues>0.076705225 -0.6586347</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.0002734356</internalNodes>
          <leafValues>-0.18772371 0.22378133</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.053730275</internalNodes>
          <leafValues>0.48473474 -0.09106225</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.028043184</internalNodes>
          <leafValues>0.29187799 -0.13785419</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0022242703</internalNodes>
          <leafValues>0.25220302 -0.2061086</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.0072089043</internalNodes>
          <leafValues>-0.6306908 0.0729043</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0067580966</internalNodes>
          <leafValues>-0.89223015 0.029038556</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.039968386</internalNodes>
          <leafValues>0.5817887 -0.075731665</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.0006514083</internalNodes>
          <leafValues>0.16811804 -0.2417957</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.010395451</internalNodes>
          <leafValues>-0.67860246 0.059850305</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.013210936</internalNodes>
          <leafValues>-0.12229999 0.28384367</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.0069029923</internalNodes>
          <leafValues>0.045951348 -0.75804204</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.013165582</internalNodes>
          <leafValues>0.25124958 -0.13230555</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.030742917</internalNodes>
          <leafValues>-0.14753245 0.236119</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0068069417</internalNodes>
          <leafValues>0.0572629 -0.62364274</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.05215063</internalNodes>
          <leafValues>0.4457227 -0.08379348</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0035710102</internalNodes>
          <leafValues>0.10355417 -0.33503667</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.026657784</internalNodes>
          <leafValues>-0.2697423 0.12952971</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.015682036</internalNodes>
          <leafValues>0.32981974 -0.103084035</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.016350958</internalNodes>
          <leafValues>0.2202345 -0.19396655</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.0013086866</internalNodes>
          <leafValues>0.18527207 -0.21432729</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.2717178</internalNodes>
          <leafValues>-0.056146894 0.7394602</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.006580004</internalNodes>
          <leafValues>-0.4951869 0.06913846</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.005469902</internalNodes>
          <leafValues>0.033598162 -0.6775609</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.015140129</internalNodes>
          <leafValues>0.23726308 -0.121127225</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.00030244567</internalNodes>
          <leafValues>-0.09569977 0.29589182</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-1.3844914</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 394 0.15310428</internalNodes>
          <leafValues>-0.42274413 0.44226927</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.17849475</internalNodes>
          <leafValues>-0.37396556 0.30860832</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0093049165</internalNodes>
          <leafValues>0.20472927 -0.36613438</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.0055816164</internalNodes>
          <leafValues>-0.52149576 0.14689375</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.022500873</internalNodes>
          <leafValues>0.5058029 -0.13566704</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.0069559566</internalNodes>
          <leafValues>-0.47645855 0.058753394</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.015319889</internalNodes>
          <leafValues>0.26630196 -0.1625357</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 0.007118083</internalNodes>
          <leafValues>-0.12818772 0.26298076</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.009415392</internalNodes>
          <leafValues>-0.09262723 0.3414835</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.0043257168</internalNodes>
          <leafValues>-0.61696684 0.051525664</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -0.0055224374</internalNodes>
          <leafValues>0.27019167 -0.13533734</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 0.012684837</internalNodes>
          <leafValues>-0.08820611 0.36242774</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.25521708</internalNodes>
          <leafValues>-0.044580977 0.8882386</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.0006905779</internalNodes>
          <leafValues>0.1659731 -0.25349426</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.00013700608</internalNodes>
          <leafValues>-0.15459111 0.24156295</leafValues></_>
        <_>
          <internalNodes>0 -1 611 -0.0008805838</internalNodes>
          <leafValues>0.14717712 -0.22498189</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.030758407</internalNodes>
          <leafValues>0.27899426 -0.14850159</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.13500589</internalNodes>
          <leafValues>0.40825993 -0.080621816</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.008193495</internalNodes>
          <leafValues>-0.55514205 0.068087034</leafValues></_>
        <_>
          <internalNodes>0 -1 588 0.013945178</internalNodes>
          <leafValues>-0.11123889 0.29477468</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.104010165</internalNodes>
          <leafValues>-0.0659463 0.44384515</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.004778601</internalNodes>
          <leafValues>-0.5394667 0.058617834</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.0053622997</internalNodes>
          <leafValues>0.04484793 -0.6208645</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.02176625</internalNodes>
          <leafValues>-0.08772012 0.3352242</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0056025498</internalNodes>
          <leafValues>0.14516196 -0.19912566</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.000648052</internalNodes>
          <leafValues>0.13657595 -0.19634646</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.010278741</internalNodes>
          <leafValues>0.037218243 -0.80656195</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0013016027</internalNodes>
          <leafValues>0.13261464 -0.20625895</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.03318365</internalNodes>
          <leafValues>-0.14312865 0.2240074</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.020418799</internalNodes>
          <leafValues>0.26129755 -0.10656256</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0047371015</internalNodes>
          <leafValues>-0.11316705 0.24696422</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.014951812</internalNodes>
          <leafValues>0.034856163 -0.80763006</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.0073409947</internalNodes>
          <leafValues>0.028454985 -0.7233437</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.038421355</internalNodes>
          <leafValues>0.82526034 -0.038141813</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.014813973</internalNodes>
          <leafValues>-0.09070253 0.28136608</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.00020730234</internalNodes>
          <leafValues>-0.1451155 0.19203009</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.22853659</internalNodes>
          <leafValues>0.46745896 -0.057211135</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.0041554393</internalNodes>
          <leafValues>0.22620091 -0.12836955</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.003192402</internalNodes>
          <leafValues>0.052594103 -0.573489</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.0068281684</internalNodes>
          <leafValues>-0.46012092 0.04730896</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.027677063</internalNodes>
          <leafValues>0.36672595 -0.0723951</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.18745431</internalNodes>
          <leafValues>-0.042203046 0.5453325</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.0013790005</internalNodes>
          <leafValues>0.15935118 -0.2065116</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.020164872</internalNodes>
          <leafValues>-0.1324619 0.1938818</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.3532462</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 664 0.05392339</internalNodes>
          <leafValues>-0.36938533 0.41995755</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0050737225</internalNodes>
          <leafValues>0.21997322 -0.4262562</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.01763534</internalNodes>
          <leafValues>0.24326305 -0.32860416</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.048828885</internalNodes>
          <leafValues>-0.10101049 0.45407638</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0012877672</internalNodes>
          <leafValues>0.11742845 -0.34150288</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.012627994</internalNodes>
          <leafValues>-0.48698616 0.10260061</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.011323694</internalNodes>
          <leafValues>-0.23285267 0.19086567</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.006792021</internalNodes>
          <leafValues>0.087422706 -0.5572293</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.001205136</internalNodes>
          <leafValues>-0.15198018 0.24617045</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.004649363</internalNodes>
          <leafValues>-0.111220896 0.3197507</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0030045016</internalNodes>
          <leafValues>-0.58117753 0.044912644</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.014815003</internalNodes>
          <leafValues>0.43152422 -0.08109665</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.0012087908</internalNodes>
          <leafValues>0.14799319 -0.19322258</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.011525709</internalNodes>
          <leafValues>-0.56687987 0.034495324</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.026585152</internalNodes>
          <leafValues>0.57447743 -0.048866864</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.13205138</internalNodes>
          <leafValues>-0.043739755 0.59652483</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.014606019</internalNodes>
          <leafValues>-0.15243472 0.16472949</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.5856484</internalNodes>
          <leafValues>0.82733804 -0.03861896</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.01547776</internalNodes>
          <leafValues>0.24366577 -0.1176694</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 -0.0003360784</internalNodes>
          <leafValues>0.27459753 -0.09384197</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0011846058</internalNodes>
          <leafValues>0.15668663 -0.14453112</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.039546356</internalNodes>
          <leafValues>-0.09500683 0.28649786</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0630175</internalNodes>
          <leafValues>0.39790645 -0.06115298</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0037908358</internalNodes>
          <leafValues>-0.48088533 0.053856917</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.019708894</internalNodes>
          <leafValues>0.039548006 -0.5686996</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.031786993</internalNodes>
          <leafValues>-0.11119475 0.21283156</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.00051982334</internalNodes>
          <leafValues>0.15510583 -0.16332574</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.023579333</internalNodes>
          <leafValues>-0.1624853 0.1520627</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.89715254</internalNodes>
          <leafValues>-0.67338014 0.035049926</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0040358054</internalNodes>
          <leafValues>0.10363468 -0.24034636</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.015559686</internalNodes>
          <leafValues>0.029090328 -0.7571993</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.00987038</internalNodes>
          <leafValues>-0.64864075 0.03091946</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.45602828</internalNodes>
          <leafValues>-0.027697196 0.9603089</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.033433333</internalNodes>
          <leafValues>0.2630878 -0.07783582</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.006028336</internalNodes>
          <leafValues>0.043478772 -0.5273044</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 0.0026828356</internalNodes>
          <leafValues>0.034214165 -0.6010197</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.0060102306</internalNodes>
          <leafValues>0.031833164 -0.58896935</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.014928126</internalNodes>
          <leafValues>0.39992744 -0.057882957</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 0.0005254933</internalNodes>
          <leafValues>-0.06951023 0.3303398</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.018102225</internalNodes>
          <leafValues>-0.14943159 0.14024928</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.004735685</internalNodes>
          <leafValues>0.035797175 -0.62727296</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.005665823</internalNodes>
          <leafValues>-0.70783776 0.026164021</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 0.0002632207</internalNodes>
          <leafValues>-0.10222077 0.23934346</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.033050545</internalNodes>
          <leafValues>-0.17133945 0.13006414</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.03761331</internalNodes>
          <leafValues>-0.21939711 0.121168345</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.00082103256</internalNodes>
          <leafValues>0.14425607 -0.17262131</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.0023348096</internalNodes>
          <leafValues>-0.09869731 0.24582398</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.11876185</internalNodes>
          <leafValues>-0.06664973 0.35239866</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.00018897335</internalNodes>
          <leafValues>0.13484511 -0.16093923</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.005710693</internalNodes>
          <leafValues>0.028839022 -0.6445446</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.0025729234</internalNodes>
          <leafValues>0.105458885 -0.18110685</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.2391037</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1060 0.049392007</internalNodes>
          <leafValues>-0.42886883 0.34126705</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.041755833</internalNodes>
          <leafValues>-0.31167608 0.30809072</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.012170244</internalNodes>
          <leafValues>-0.32171485 0.19060245</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.0042643715</internalNodes>
          <leafValues>-0.27703694 0.2390035</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0153476205</internalNodes>
          <leafValues>-0.16744666 0.3616407</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.016229637</internalNodes>
          <leafValues>0.23172331 -0.18227811</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.00013447783</internalNodes>
          <leafValues>0.15511392 -0.28513214</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.0121552255</internalNodes>
          <leafValues>-0.6049612 0.05635579</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.009710533</internalNodes>
          <leafValues>-0.14473413 0.2782505</leafValues></_>
        <_>
          <internalNodes>0 -1 552 0.004771941</internalNodes>
          <leafValues>0.037349805 -0.6638541</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.005852028</internalNodes>
          <leafValues>-0.15307672 0.22307342</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.0057742447</internalNodes>
          <leafValues>-0.18146445 0.18762459</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.002832332</internalNodes>
          <leafValues>0.21200953 -0.16203013</leafValues></_>
        <_>
          <internalNodes>0 -1 995 0.003400215</internalNodes>
          <leafValues>0.032201182 -0.6621205</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.00029773434</internalNodes>
          <leafValues>-0.10854556 0.27015838</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.3600496</internalNodes>
          <leafValues>0.6698519 -0.03866584</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0038824384</internalNodes>
          <leafValues>-0.3933997 0.08421326</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.07140279</internalNodes>
          <leafValues>0.5715623 -0.049756523</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.004105506</internalNodes>
          <leafValues>0.17872138 -0.15833879</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.0013268425</internalNodes>
          <leafValues>-0.14831592 0.2138299</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -4.9193008e-05</internalNodes>
          <leafValues>0.2177268 -0.12442172</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0013143467</internalNodes>
          <leafValues>-0.19407012 0.15100656</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.55712366</internalNodes>
          <leafValues>0.6648785 -0.03381267</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.00022304266</internalNodes>
          <leafValues>-0.101836465 0.2348392</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.08794954</internalNodes>
          <leafValues>-0.14705998 0.18959954</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.014514595</internalNodes>
          <leafValues>0.2428418 -0.13750811</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0044220593</internalNodes>
          <leafValues>-0.70580983 0.031496182</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.00039522393</internalNodes>
          <leafValues>-0.16167763 0.1516826</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.008125488</internalNodes>
          <leafValues>0.04251754 -0.68624383</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.00015163593</internalNodes>
          <leafValues>0.22548743 -0.118769936</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.00029968482</internalNodes>
          <leafValues>-0.09115221 0.27803257</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.015566569</internalNodes>
          <leafValues>0.2526447 -0.093143076</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.049442053</internalNodes>
          <leafValues>0.4394876 -0.058574047</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.0031194484</internalNodes>
          <leafValues>0.06999965 -0.39181274</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0012124784</internalNodes>
          <leafValues>0.060641527 -0.362524</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.00017680539</internalNodes>
          <leafValues>0.22983345 -0.10069789</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0020578173</internalNodes>
          <leafValues>-0.4962014 0.04777083</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.0046096714</internalNodes>
          <leafValues>0.10200382 -0.23392734</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.32677442</internalNodes>
          <leafValues>-0.036159843 0.77885425</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.0024251556</internalNodes>
          <leafValues>-0.12718171 0.20222586</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 -0.00041257756</internalNodes>
          <leafValues>-0.17249474 0.14394666</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.0053062695</internalNodes>
          <leafValues>-0.30517834 0.08468242</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.02810132</internalNodes>
          <leafValues>0.36443633 -0.0811736</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 0.0016180164</internalNodes>
          <leafValues>-0.115194164 0.22718848</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.005897538</internalNodes>
          <leafValues>0.03578342 -0.6916745</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0002929306</internalNodes>
          <leafValues>-0.09097508 0.2585777</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.2792116</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 169 0.020845857</internalNodes>
          <leafValues>-0.31023103 0.4122682</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.0065684323</internalNodes>
          <leafValues>0.18149321 -0.3438507</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 -0.022184808</internalNodes>
          <leafValues>0.36725518 -0.15635656</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.01804826</internalNodes>
          <leafValues>0.1113211 -0.49482554</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.009227394</internalNodes>
          <leafValues>-0.16635324 0.29871675</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.00047315814</internalNodes>
          <leafValues>-0.11427809 0.35162526</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.00040402712</internalNodes>
          <leafValues>-0.11671538 0.34173375</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -0.0073576896</internalNodes>
          <leafValues>-0.16843332 0.19367822</leafValues></_>
        <_>
          <internalNodes>0 -1 787 0.0036691057</internalNodes>
          <leafValues>0.092414066 -0.4306449</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.014443101</internalNodes>
          <leafValues>-0.3619602 0.10173292</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.00079240126</internalNodes>
          <leafValues>0.28602594 -0.12478056</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.02121433</internalNodes>
          <leafValues>-0.08714181 0.3391978</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.001471692</internalNodes>
          <leafValues>0.174856 -0.21549635</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.00973729</internalNodes>
          <leafValues>-0.46067914 0.06824009</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.006384393</internalNodes>
          <leafValues>-0.10948764 0.33041692</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.00032513333</internalNodes>
          <leafValues>0.3365162 -0.08440303</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.00015703322</internalNodes>
          <leafValues>-0.158039 0.17625432</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.5103788</internalNodes>
          <leafValues>0.603963 -0.048795644</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.014386738</internalNodes>
          <leafValues>-0.2937029 0.10830675</leafValues></_>
        <_>
          <internalNodes>0 -1 678 0.011344831</internalNodes>
          <leafValues>0.05736169 -0.43977028</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.020015407</internalNodes>
          <leafValues>-0.06672123 0.43327752</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.06363678</internalNodes>
          <leafValues>-0.03499603 0.7699308</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.0016050325</internalNodes>
          <leafValues>0.12376973 -0.23950858</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.0009298709</internalNodes>
          <leafValues>-0.16848958 0.16219006</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.07320203</internalNodes>
          <leafValues>0.47141865 -0.05786972</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0080053825</internalNodes>
          <leafValues>-0.51925504 0.06338128</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00081724883</internalNodes>
          <leafValues>-0.11788529 0.24141394</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.014066912</internalNodes>
          <leafValues>-0.38477883 0.07035711</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.00043436582</internalNodes>
          <leafValues>0.36484873 -0.0756257</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.021878647</internalNodes>
          <leafValues>-0.07256064 0.32859176</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.003192575</internalNodes>
          <leafValues>0.11136438 -0.22918266</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.013876151</internalNodes>
          <leafValues>0.031749174 -0.83667856</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.00030304352</internalNodes>
          <leafValues>0.2986895 -0.09512837</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.0016017007</internalNodes>
          <leafValues>0.11272458 -0.24101937</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.0033642715</internalNodes>
          <leafValues>-0.12552272 0.21562925</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 0.014284579</internalNodes>
          <leafValues>-0.039614815 0.61500245</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.0016337086</internalNodes>
          <leafValues>-0.23240283 0.12340797</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.021240387</internalNodes>
          <leafValues>0.05893494 -0.43935648</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.012177926</internalNodes>
          <leafValues>0.0695008 -0.3699642</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 0.0003229102</internalNodes>
          <leafValues>-0.08673329 0.2847128</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.18709585</internalNodes>
          <leafValues>-0.108110644 0.25356072</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.0015697175</internalNodes>
          <leafValues>0.10108463 -0.2639764</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.0047813472</internalNodes>
          <leafValues>-0.10083887 0.27420095</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.0055789785</internalNodes>
          <leafValues>0.035175998 -0.7697381</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.008778511</internalNodes>
          <leafValues>-0.23123792 0.09290815</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.00061231444</internalNodes>
          <leafValues>-0.08902548 0.26962036</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.0050055343</internalNodes>
          <leafValues>0.05090799 -0.43400437</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 0.0003716437</internalNodes>
          <leafValues>-0.09137541 0.24366704</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>70</maxWeakCount>
      <stageThreshold>-1.279506</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 84 0.06475618</internalNodes>
          <leafValues>-0.31236896 0.32583332</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.014887338</internalNodes>
          <leafValues>0.1964502 -0.35299402</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.03365842</internalNodes>
          <leafValues>-0.23440108 0.2152325</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.011421222</internalNodes>
          <leafValues>-0.47135624 0.13555945</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.00042987574</internalNodes>
          <leafValues>-0.2181637 0.15435335</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.03966913</internalNodes>
          <leafValues>0.30629116 -0.12202849</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.016443897</internalNodes>
          <leafValues>-0.41084346 0.076575264</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.0024536573</internalNodes>
          <leafValues>-0.30512488 0.07142091</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.11675919</internalNodes>
          <leafValues>0.3460769 -0.074536</leafValues></_>
        <_>
          <internalNodes>0 -1 872 0.0052495496</internalNodes>
          <leafValues>0.057830952 -0.50702137</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.32154587</internalNodes>
          <leafValues>0.56741273 -0.06514222</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.012050729</internalNodes>
          <leafValues>-0.73577327 0.063052215</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.0047923294</internalNodes>
          <leafValues>-0.49869668 0.024028203</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.00042213482</internalNodes>
          <leafValues>-0.07382172 0.31739423</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.010740299</internalNodes>
          <leafValues>0.06595747 -0.35909632</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.0006209365</internalNodes>
          <leafValues>-0.094698824 0.23208062</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.011480745</internalNodes>
          <leafValues>0.022789737 -0.6028475</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.001735389</internalNodes>
          <leafValues>0.083844 -0.24625646</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.22796556</internalNodes>
          <leafValues>-0.04480097 0.58695793</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.011676947</internalNodes>
          <leafValues>0.28574532 -0.080819316</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.008033685</internalNodes>
          <leafValues>-0.13711832 0.17965855</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.0027750386</internalNodes>
          <leafValues>-0.13634562 0.17862153</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.019129636</internalNodes>
          <leafValues>0.02650408 -0.8245349</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.00058999006</internalNodes>
          <leafValues>0.13624541 -0.15957728</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.0038367691</internalNodes>
          <leafValues>-0.115135826 0.21685666</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0022431877</internalNodes>
          <leafValues>0.19840175 -0.108702436</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.012247704</internalNodes>
          <leafValues>-0.06955155 0.33376974</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.013283294</internalNodes>
          <leafValues>0.2346443 -0.091492385</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.043219246</internalNodes>
          <leafValues>-0.13031188 0.20984629</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0062145125</internalNodes>
          <leafValues>-0.7321576 0.02665314</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.0048546875</internalNodes>
          <leafValues>-0.39499143 0.048684683</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.00556327</internalNodes>
          <leafValues>0.038549256 -0.5411686</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.00026729683</internalNodes>
          <leafValues>0.2429343 -0.090277925</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.005298419</internalNodes>
          <leafValues>-0.11822005 0.16737135</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.02387301</internalNodes>
          <leafValues>0.3818186 -0.060014516</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0016941815</internalNodes>
          <leafValues>-0.19127102 0.11639837</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -4.4056036e-05</internalNodes>
          <leafValues>0.15402268 -0.13595434</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0035964036</internalNodes>
          <leafValues>0.22219513 -0.092146374</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.008885602</internalNodes>
          <leafValues>0.024003573 -0.78722143</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.0011554018</internalNodes>
          <leafValues>0.1677564 -0.116606936</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.006443927</internalNodes>
          <leafValues>-0.7267634 0.0314831</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.4020633</internalNodes>
          <leafValues>0.8854937 -0.026722163</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.00020888128</internalNodes>
          <leafValues>-0.08514249 0.20146692</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.0053425543</internalNodes>
          <leafValues>-0.2369145 0.075829595</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.1383742</internalNodes>
          <leafValues>0.6747275 -0.03175366</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.004689317</internalNodes>
          <leafValues>0.03421748 -0.73085976</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.012267604</internalNodes>
          <leafValues>-0.06497513 0.3329101</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.00039221035</internalNodes>
          <leafValues>-0.06750761 0.2741625</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 -0.0022683574</internalNodes>
          <leafValues>-0.34266827 0.06134426</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.012938747</internalNodes>
          <leafValues>-0.08283639 0.221621</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.00026183453</internalNodes>
          <leafValues>0.22388504 -0.089643456</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.011124071</internalNodes>
          <leafValues>0.03786585 -0.5900321</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.0004824903</internalNodes>
          <leafValues>-0.07044184 0.26775667</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.0059519825</internalNodes>
          <leafValues>0.034709673 -0.6064907</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.013178712</internalNodes>
          <leafValues>0.31481254 -0.065203235</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.0035257326</internalNodes>
          <leafValues>0.100868054 -0.18712129</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.0027509034</internalNodes>
          <leafValues>-0.57170004 0.034217604</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.004764537</internalNodes>
          <leafValues>-0.091704115 0.20841138</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.0003405562</internalNodes>
          <leafValues>0.14362027 -0.12934811</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0042847865</internalNodes>
          <leafValues>-0.34550658 0.05818821</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.00072400924</internalNodes>
          <leafValues>-0.09608917 0.20034793</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.007817527</internalNodes>
          <leafValues>0.029778806 -0.67566293</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.012673952</internalNodes>
          <leafValues>-0.19209895 0.1000857</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.019851668</internalNodes>
          <leafValues>0.021425271 -0.8417522</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.02991121</internalNodes>
          <leafValues>-0.058671147 0.34926623</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 0.0031142458</internalNodes>
          <leafValues>-0.05494469 0.35884628</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.050916724</internalNodes>
          <leafValues>0.035685357 -0.5758722</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.024195414</internalNodes>
          <leafValues>-0.07080343 0.2935593</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.0092499405</internalNodes>
          <leafValues>0.03394248 -0.64021057</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.014647438</internalNodes>
          <leafValues>0.018301338 -0.7839741</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.1831015</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 64 0.28897858</internalNodes>
          <leafValues>-0.33410606 0.38986015</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.011846549</internalNodes>
          <leafValues>0.30455792 -0.2921809</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.40391862</internalNodes>
          <leafValues>0.50838655 -0.11750653</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.04593549</internalNodes>
          <leafValues>-0.14607595 0.39292082</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.02992228</internalNodes>
          <leafValues>-0.15977451 0.23396514</leafValues></_>
        <_>
          <internalNodes>0 -1 585 0.17718655</internalNodes>
          <leafValues>-0.038420714 0.7617701</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.3629795</internalNodes>
          <leafValues>0.6578665 -0.045203917</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.0035843914</internalNodes>
          <leafValues>-0.49791333 0.07127829</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.05477666</internalNodes>
          <leafValues>-0.0791181 0.4138939</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.011343398</internalNodes>
          <leafValues>0.2930792 -0.08652283</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.0050567603</internalNodes>
          <leafValues>0.07446233 -0.34967566</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.008590893</internalNodes>
          <leafValues>0.12355364 -0.25995564</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.005082221</internalNodes>
          <leafValues>0.05545476 -0.4590303</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.002184191</internalNodes>
          <leafValues>-0.34009564 0.076249726</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.010639052</internalNodes>
          <leafValues>0.2252936 -0.111772366</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.025537744</internalNodes>
          <leafValues>-0.06833945 0.36158815</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.00044273894</internalNodes>
          <leafValues>0.13399483 -0.1744675</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.0054573976</internalNodes>
          <leafValues>-0.3821363 0.058328774</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.018062998</internalNodes>
          <leafValues>-0.52237654 0.038882107</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.3193906</internalNodes>
          <leafValues>-0.74867487 0.02578203</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.013636243</internalNodes>
          <leafValues>-0.21180432 0.110047765</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.15991816</internalNodes>
          <leafValues>0.8938693 -0.028645856</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 0.0039583915</internalNodes>
          <leafValues>0.037638977 -0.71064836</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -3.897392e-05</internalNodes>
          <leafValues>0.15708031 -0.12288364</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.0030670094</internalNodes>
          <leafValues>-0.2405702 0.0823847</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.07383466</internalNodes>
          <leafValues>0.023312157 -0.67331004</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.0019052349</internalNodes>
          <leafValues>0.2204441 -0.11366062</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 4.042293e-05</internalNodes>
          <leafValues>-0.11464655 0.16914542</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.003439494</internalNodes>
          <leafValues>0.03451323 -0.5819393</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.011981247</internalNodes>
          <leafValues>-0.1055067 0.18988799</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.010019964</internalNodes>
          <leafValues>-0.65168935 0.031485386</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.0027518116</internalNodes>
          <leafValues>0.036885362 -0.43059042</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.026208092</internalNodes>
          <leafValues>-0.07248056 0.2641728</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.006397124</internalNodes>
          <leafValues>-0.5756805 0.0333905</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.0013037792</internalNodes>
          <leafValues>0.11944781 -0.14329535</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.017793885</internalNodes>
          <leafValues>-0.090672016 0.22034463</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.0084907785</internalNodes>
          <leafValues>0.20701568 -0.095071785</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.013242256</internalNodes>
          <leafValues>-0.82413393 0.027589748</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.0034871565</internalNodes>
          <leafValues>-0.34156513 0.046680536</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.0004260953</internalNodes>
          <leafValues>0.25736165 -0.069165856</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.006147609</internalNodes>
          <leafValues>0.03108145 -0.60652995</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.0036455183</internalNodes>
          <leafValues>-0.59600925 0.026137935</leafValues></_>
        <_>
          <internalNodes>0 -1 671 0.0039182114</internalNodes>
          <leafValues>0.020393878 -0.77667</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.42337334</internalNodes>
          <leafValues>-0.022875827 0.9452082</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.004518631</internalNodes>
          <leafValues>0.058425378 -0.38032687</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0023165306</internalNodes>
          <leafValues>0.13047595 -0.1649025</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.011646444</internalNodes>
          <leafValues>0.357885 -0.07119092</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.06319479</internalNodes>
          <leafValues>-0.22867575 0.09435381</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.26932454</internalNodes>
          <leafValues>0.534909 -0.0359802</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.0001724044</internalNodes>
          <leafValues>0.19291493 -0.098783225</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.013393938</internalNodes>
          <leafValues>-0.07148787 0.25157532</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0059868493</internalNodes>
          <leafValues>0.17160767 -0.10787192</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.0029161326</internalNodes>
          <leafValues>-0.42651367 0.042034194</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.0041049533</internalNodes>
          <leafValues>-0.37352258 0.04843137</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.1686037</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 418 -0.13921025</internalNodes>
          <leafValues>0.28034586 -0.40409955</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.095519975</internalNodes>
          <leafValues>-0.26389188 0.21383752</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.052241735</internalNodes>
          <leafValues>0.25274652 -0.19289275</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.0007692401</internalNodes>
          <leafValues>0.148999 -0.2506344</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.02417196</internalNodes>
          <leafValues>-0.13517354 0.31855023</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.0054904697</internalNodes>
          <leafValues>0.028395463 -0.474271</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.45700747</internalNodes>
          <leafValues>0.69686306 -0.0398582</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.049529277</internalNodes>
          <leafValues>0.37825558 -0.079849616</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.005650699</internalNodes>
          <leafValues>-0.5221256 0.050256558</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.0050449115</internalNodes>
          <leafValues>-0.50777036 0.06839649</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.18856803</internalNodes>
          <leafValues>-0.07112279 0.43866277</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0010346868</internalNodes>
          <leafValues>0.19710195 -0.17074814</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.008020794</internalNodes>
          <leafValues>0.017065715 -0.7578708</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.027882172</internalNodes>
          <leafValues>-0.102063924 0.24445271</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 0.042987853</internalNodes>
          <leafValues>-0.055799253 0.39545026</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.0073882993</internalNodes>
          <leafValues>-0.35546714 0.06905141</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.007136123</internalNodes>
          <leafValues>0.009698347 -0.8250899</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0007454748</internalNodes>
          <leafValues>0.1385776 -0.16173328</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.00046682238</internalNodes>
          <leafValues>-0.06797048 0.34235924</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.0031136847</internalNodes>
          <leafValues>0.069890015 -0.34320378</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.0046986397</internalNodes>
          <leafValues>-0.60810566 0.029365996</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.013390069</internalNodes>
          <leafValues>0.32827088 -0.06425648</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0013532379</internalNodes>
          <leafValues>0.19346635 -0.1358983</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.04593733</internalNodes>
          <leafValues>0.3901256 -0.06257574</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.0023698185</internalNodes>
          <leafValues>0.044043798 -0.520376</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0.0056889537</internalNodes>
          <leafValues>0.030897863 -0.5528223</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.013734608</internalNodes>
          <leafValues>-0.10978305 0.21514769</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.0156069305</internalNodes>
          <leafValues>0.24922706 -0.09281242</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.16702917</internalNodes>
          <leafValues>-0.7013119 0.035825837</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.00031349875</internalNodes>
          <leafValues>0.12114463 -0.15887386</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.04030153</internalNodes>
          <leafValues>0.5106771 -0.046266854</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.003275953</internalNodes>
          <leafValues>-0.24229985 0.09042667</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.027319819</internalNodes>
          <leafValues>0.7214566 -0.035533864</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.0018452834</internalNodes>
          <leafValues>0.12366177 -0.1673854</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.0019675726</internalNodes>
          <leafValues>-0.11617477 0.22236358</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.00050675706</internalNodes>
          <leafValues>-0.056090396 0.33000776</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.0069250483</internalNodes>
          <leafValues>-0.84602046 0.027973276</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.017277416</internalNodes>
          <leafValues>-0.0694954 0.3011724</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.004130927</internalNodes>
          <leafValues>-0.5700348 0.03896934</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.0691122</internalNodes>
          <leafValues>0.44655207 -0.0499467</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.028037656</internalNodes>
          <leafValues>-0.11350222 0.20995921</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.00043364603</internalNodes>
          <leafValues>0.2955933 -0.07167187</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.034515455</internalNodes>
          <leafValues>-0.17922562 0.122085914</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.56689394</internalNodes>
          <leafValues>0.06692374 -0.30770317</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.0045066318</internalNodes>
          <leafValues>0.05154843 -0.41342983</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.005866255</internalNodes>
          <leafValues>0.20473367 -0.10725981</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.005378912</internalNodes>
          <leafValues>0.04558319 -0.53319114</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.011085821</internalNodes>
          <leafValues>-0.6904218 0.023358278</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.0003358554</internalNodes>
          <leafValues>-0.07971426 0.23892674</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.0045748656</internalNodes>
          <leafValues>-0.2267719 0.09095965</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 0.00056338205</internalNodes>
          <leafValues>0.12238329 -0.15271644</leafValues></_>
        <_>
          <internalNodes>0 -1 996 0.034306288</internalNodes>
          <leafValues>0.028901236 -0.6527016</leafValues></_>
        <_>
          <internalNodes>0 -1 784 0.000489312</internalNodes>
          <leafValues>-0.060874898 0.31897736</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 -0.0069185086</internalNodes>
          <leafValues>0.39064637 -0.042732343</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 -0.012955606</internalNodes>
          <leafValues>0.2151828 -0.09377218</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.008387227</internalNodes>
          <leafValues>-0.50019735 0.038314532</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 0.0028023897</internalNodes>
          <leafValues>0.03240207 -0.49412346</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 0.010562752</internalNodes>
          <leafValues>0.022775996 -0.6607221</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.07074368</internalNodes>
          <leafValues>-0.07270104 0.24320295</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 -0.00026904917</internalNodes>
          <leafValues>-0.1655966 0.11647054</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.0013376675</internalNodes>
          <leafValues>0.18522038 -0.1134799</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.0014779805</internalNodes>
          <leafValues>0.22217599 -0.0822687</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.0042600036</internalNodes>
          <leafValues>-0.09699693 0.194908</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>77</maxWeakCount>
      <stageThreshold>-1.1247716</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 522 0.060600005</internalNodes>
          <leafValues>-0.2311036 0.43554443</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.009455461</internalNodes>
          <leafValues>-0.11771646 0.33507922</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.0062613348</internalNodes>
          <leafValues>0.13465509 -0.27776724</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.03426712</internalNodes>
          <leafValues>-0.12005809 0.40824896</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.022522405</internalNodes>
          <leafValues>0.3449196 -0.059184577</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00052885566</internalNodes>
          <leafValues>-0.157567 0.1681373</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.018585496</internalNodes>
          <leafValues>-0.121546395 0.23858714</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.012435949</internalNodes>
          <leafValues>-0.3631882 0.04329084</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0004006481</internalNodes>
          <leafValues>0.17329836 -0.14080928</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.008957194</internalNodes>
          <leafValues>-0.57088137 0.028612094</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.0028628907</internalNodes>
          <leafValues>-0.13250835 0.18247862</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.0015998564</internalNodes>
          <leafValues>-0.11658963 0.29812604</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.045367252</internalNodes>
          <leafValues>0.04342718 -0.6166291</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -3.8999795e-05</internalNodes>
          <leafValues>0.21565226 -0.0963975</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.004945772</internalNodes>
          <leafValues>0.119519725 -0.17354743</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.004295431</internalNodes>
          <leafValues>-0.28136444 0.09750666</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.060076855</internalNodes>
          <leafValues>-0.038640894 0.57401454</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.91432774</internalNodes>
          <leafValues>-0.7157573 0.034703195</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.008469048</internalNodes>
          <leafValues>0.20733948 -0.09160198</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.13743365</internalNodes>
          <leafValues>-0.02777617 0.782011</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.35454714</internalNodes>
          <leafValues>0.52667916 -0.033621524</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.010564356</internalNodes>
          <leafValues>-0.3341701 0.06315237</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 0.00050948304</internalNodes>
          <leafValues>-0.07722278 0.2494008</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.0052574705</internalNodes>
          <leafValues>0.057389192 -0.29908314</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.14882615</internalNodes>
          <leafValues>-0.026066564 0.69473207</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.0063780975</internalNodes>
          <leafValues>0.061064363 -0.38398919</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0004339193</internalNodes>
          <leafValues>-0.07477722 0.2629569</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.0053252205</internalNodes>
          <leafValues>0.03277102 -0.6377247</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.0058403825</internalNodes>
          <leafValues>-0.42106622 0.033381265</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.011800825</internalNodes>
          <leafValues>-0.13457733 0.13513145</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.0004074796</internalNodes>
          <leafValues>0.28084975 -0.065888025</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 0.0013805254</internalNodes>
          <leafValues>0.10077145 -0.1781927</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0005276335</internalNodes>
          <leafValues>-0.13321172 0.13975519</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.04508841</internalNodes>
          <leafValues>0.60487264 -0.027854325</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.0132478215</internalNodes>
          <leafValues>0.13282053 -0.13061243</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.013530552</internalNodes>
          <leafValues>0.14147013 -0.12214998</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.0041926103</internalNodes>
          <leafValues>-0.09464749 0.19052961</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.042530492</internalNodes>
          <leafValues>0.03167833 -0.613709</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.000465194</internalNodes>
          <leafValues>-0.06589781 0.27596036</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 0.0056312075</internalNodes>
          <leafValues>0.031012384 -0.6433971</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 0.008910738</internalNodes>
          <leafValues>0.013736382 -0.862986</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.0024279892</internalNodes>
          <leafValues>0.106092125 -0.15356313</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.0078775585</internalNodes>
          <leafValues>-0.3410534 0.055464566</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.012039233</internalNodes>
          <leafValues>-0.21828932 0.07738707</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 -0.15715273</internalNodes>
          <leafValues>0.8196722 -0.019764872</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.00089214125</internalNodes>
          <leafValues>0.08149571 -0.21392481</leafValues></_>
        <_>
          <internalNodes>0 -1 939 0.026352134</internalNodes>
          <leafValues>-0.1096644 0.159131</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.006117261</internalNodes>
          <leafValues>0.047199804 -0.36464894</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 3.316119e-05</internalNodes>
          <leafValues>-0.089698955 0.19612776</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.0004049354</internalNodes>
          <leafValues>-0.05588459 0.2742358</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.005828443</internalNodes>
          <leafValues>-0.7839774 0.021843934</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.0010443777</internalNodes>
          <leafValues>0.1896454 -0.08741245</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0012969403</internalNodes>
          <leafValues>-0.08654371 0.1918945</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.032779146</internalNodes>
          <leafValues>0.27541247 -0.05531409</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.0036281352</internalNodes>
          <leafValues>0.023623468 -0.6723608</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 0.00027491624</internalNodes>
          <leafValues>-0.0778771 0.20394297</leafValues></_>
        <_>
          <internalNodes>0 -1 601 0.0029806388</internalNodes>
          <leafValues>0.03225827 -0.5060629</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.004338117</internalNodes>
          <leafValues>-0.24789901 0.05970537</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -3.636589e-05</internalNodes>
          <leafValues>0.1740704 -0.09352331</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0036671977</internalNodes>
          <leafValues>-0.38924944 0.04098357</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.0005097596</internalNodes>
          <leafValues>-0.05220165 0.306831</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.003258684</internalNodes>
          <leafValues>0.025041796 -0.6679939</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.00041856949</internalNodes>
          <leafValues>0.24760368 -0.065814875</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.059359565</internalNodes>
          <leafValues>0.028597161 -0.6358903</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.0042589693</internalNodes>
          <leafValues>-0.13432294 0.113376744</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.03214644</internalNodes>
          <leafValues>0.16685168 -0.08791546</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0013092239</internalNodes>
          <leafValues>-0.112497225 0.15345484</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.006745627</internalNodes>
          <leafValues>0.028323589 -0.56288445</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.0621719</internalNodes>
          <leafValues>0.30039862 -0.054132573</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.0043529137</internalNodes>
          <leafValues>-0.07644894 0.20711455</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.0011241792</internalNodes>
          <leafValues>0.1503609 -0.111372985</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.009456512</internalNodes>
          <leafValues>0.020120589 -0.9022742</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.053791694</internalNodes>
          <leafValues>-0.2962327 0.044911686</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.018188864</internalNodes>
          <leafValues>0.17568697 -0.08449627</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.015812866</internalNodes>
          <leafValues>-0.078101754 0.20718026</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.003242002</internalNodes>
          <leafValues>0.052729946 -0.2985806</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -3.7450183e-05</internalNodes>
          <leafValues>0.16949108 -0.0926699</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>85</maxWeakCount>
      <stageThreshold>-1.104838</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 0.1245081</internalNodes>
          <leafValues>-0.3023405 0.26030535</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.003422833</internalNodes>
          <leafValues>0.15332073 -0.3526743</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.0047596293</internalNodes>
          <leafValues>-0.19136275 0.17111209</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.04211489</internalNodes>
          <leafValues>0.42674595 -0.046492036</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.006023122</internalNodes>
          <leafValues>0.100854285 -0.24390072</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.0058889426</internalNodes>
          <leafValues>-0.43249512 0.07789609</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.008810474</internalNodes>
          <leafValues>0.020760247 -0.6475293</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.000510244</internalNodes>
          <leafValues>0.10795327 -0.21889085</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.071783215</internalNodes>
          <leafValues>-0.024480186 0.81833273</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.018659001</internalNodes>
          <leafValues>0.21037471 -0.106050506</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.007713652</internalNodes>
          <leafValues>0.053638592 -0.3329442</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0018417428</internalNodes>
          <leafValues>-0.22122389 0.094027415</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.014747235</internalNodes>
          <leafValues>-0.10707787 0.18662305</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0007301419</internalNodes>
          <leafValues>0.06142796 -0.26335448</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.0005189782</internalNodes>
          <leafValues>0.27536544 -0.06655247</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.026452478</internalNodes>
          <leafValues>-0.04836242 0.33938107</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.019764595</internalNodes>
          <leafValues>0.23280342 -0.06725898</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.010220204</internalNodes>
          <leafValues>-0.122871526 0.14320062</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.0060639447</internalNodes>
          <leafValues>-0.534098 0.03078325</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.030080106</internalNodes>
          <leafValues>0.023359418 -0.6665389</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.005708837</internalNodes>
          <leafValues>0.12916616 -0.14938807</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.28419292</internalNodes>
          <leafValues>0.022053568 -0.6800274</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.00033387233</internalNodes>
          <leafValues>0.23948269 -0.0722642</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.007172841</internalNodes>
          <leafValues>-0.15816422 0.11022814</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.002002781</internalNodes>
          <leafValues>-0.6060373 0.024753504</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.007227938</internalNodes>
          <leafValues>-0.56041235 0.027159411</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0004120302</internalNodes>
          <leafValues>0.2418281 -0.07109548</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.0009776142</internalNodes>
          <leafValues>0.11532001 -0.13438158</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.0077576893</internalNodes>
          <leafValues>0.024720721 -0.67023695</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.017854147</internalNodes>
          <leafValues>0.2077687 -0.07750949</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.03552056</internalNodes>
          <leafValues>0.45522055 -0.04198105</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.0079240985</internalNodes>
          <leafValues>-0.4509973 0.04304295</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.0917982</internalNodes>
          <leafValues>-0.060251724 0.29386652</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.02425861</internalNodes>
          <leafValues>-0.22620566 0.074357346</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.0038170791</internalNodes>
          <leafValues>0.0145196235 -0.88390493</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.00036938715</internalNodes>
          <leafValues>0.2486316 -0.06445404</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0024794913</internalNodes>
          <leafValues>-0.4877351 0.037455007</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.014079495</internalNodes>
          <leafValues>-0.63790435 0.01882889</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.00034878528</internalNodes>
          <leafValues>0.22510344 -0.0660968</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.05977572</internalNodes>
          <leafValues>0.72098935 -0.0185437</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.011618918</internalNodes>
          <leafValues>-0.08063332 0.18169658</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.059089735</internalNodes>
          <leafValues>0.29931232 -0.049481243</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 -0.019041754</internalNodes>
          <leafValues>0.20911658 -0.07140045</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.00065289286</internalNodes>
          <leafValues>0.13778283 -0.12267156</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 -0.00096393353</internalNodes>
          <leafValues>-0.2699503 0.0525736</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.00038228455</internalNodes>
          <leafValues>0.24554674 -0.059624493</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 0.0039768545</internalNodes>
          <leafValues>0.032695945 -0.42267433</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.001617767</internalNodes>
          <leafValues>-0.14521655 0.09529893</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.004520717</internalNodes>
          <leafValues>0.046467256 -0.31829584</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.0023252792</internalNodes>
          <leafValues>-0.030088125 0.5443581</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.0024651913</internalNodes>
          <leafValues>0.027473884 -0.61609805</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.00049621623</internalNodes>
          <leafValues>0.26170632 -0.057687156</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.0046150954</internalNodes>
          <leafValues>-0.27924773 0.05234664</leafValues></_>
        <_>
          <internalNodes>0 -1 966 4.257799e-05</internalNodes>
          <leafValues>-0.11735616 0.11722656</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.003395496</internalNodes>
          <leafValues>0.02528197 -0.53825116</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 0.0005700213</internalNodes>
          <leafValues>-0.05575182 0.25077152</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.004234179</internalNodes>
          <leafValues>-0.8426351 0.016999492</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.00045728107</internalNodes>
          <leafValues>0.09495801 -0.13907485</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.000618042</internalNodes>
          <leafValues>-0.039791524 0.34042868</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.0061875605</internalNodes>
          <leafValues>0.0367848 -0.40691474</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.39786464</internalNodes>
          <leafValues>0.3505586 -0.041470554</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 0.0033843508</internalNodes>
          <leafValues>0.071493715 -0.25198358</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0071269674</internalNodes>
          <leafValues>0.18002391 -0.08500002</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.0070686294</internalNodes>
          <leafValues>0.024677483 -0.62376225</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.0074494225</internalNodes>
          <leafValues>0.025442017 -0.4878911</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.043543972</internalNodes>
          <leafValues>-0.034676835 0.4153403</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.015878847</internalNodes>
          <leafValues>0.5798483 -0.02349523</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0113305105</internalNodes>
          <leafValues>-0.6328979 0.024711287</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.0013202042</internalNodes>
          <leafValues>0.15598609 -0.10105393</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0063705193</internalNodes>
          <leafValues>0.18093538 -0.09672425</leafValues></_>
        <_>
          <internalNodes>0 -1 35 0.0136479195</internalNodes>
          <leafValues>-0.08432046 0.17636754</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0059432127</internalNodes>
          <leafValues>-0.29521665 0.059272096</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.002312569</internalNodes>
          <leafValues>0.038347933 -0.37435046</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.010890798</internalNodes>
          <leafValues>-0.45054445 0.032856606</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.00037659172</internalNodes>
          <leafValues>0.23347671 -0.0614817</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.0065042097</internalNodes>
          <leafValues>-0.17999643 0.08421032</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.000859144</internalNodes>
          <leafValues>0.12126766 -0.13912295</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.0066283476</internalNodes>
          <leafValues>-0.10184687 0.15096794</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.009302387</internalNodes>
          <leafValues>-0.064092964 0.2175457</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.026597708</internalNodes>
          <leafValues>-0.09808321 0.1835317</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.0056286547</internalNodes>
          <leafValues>0.16698492 -0.08914655</leafValues></_>
        <_>
          <internalNodes>0 -1 872 0.0025061634</internalNodes>
          <leafValues>0.05828446 -0.24774405</leafValues></_>
        <_>
          <internalNodes>0 -1 705 0.00036303847</internalNodes>
          <leafValues>-0.061676968 0.24740335</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.0012407494</internalNodes>
          <leafValues>-0.14968593 0.10049235</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.0059960056</internalNodes>
          <leafValues>0.025437616 -0.5326097</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>94</maxWeakCount>
      <stageThreshold>-1.1240069</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1020 0.018464636</internalNodes>
          <leafValues>-0.31158456 0.24680074</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.014445022</internalNodes>
          <leafValues>0.20701373 -0.23963663</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.011877166</internalNodes>
          <leafValues>0.22096397 -0.14688118</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.0024710954</internalNodes>
          <leafValues>0.107004166 -0.24911334</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.015528442</internalNodes>
          <leafValues>-0.086909205 0.297228</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0038349517</internalNodes>
          <leafValues>-0.22635412 0.0826803</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.19032195</internalNodes>
          <leafValues>-0.013925204 0.5712196</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.000641741</internalNodes>
          <leafValues>0.15702324 -0.1419363</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.006127945</internalNodes>
          <leafValues>-0.4815334 0.020823091</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.0035193972</internalNodes>
          <leafValues>0.11885078 -0.14785464</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.0002822922</internalNodes>
          <leafValues>0.11709154 -0.1595202</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.04765916</internalNodes>
          <leafValues>-0.13972475 0.14530584</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.023160648</internalNodes>
          <leafValues>-0.1304259 0.15619522</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.00016672241</internalNodes>
          <leafValues>-0.08062581 0.19542997</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.0044490118</internalNodes>
          <leafValues>0.24650937 -0.08236539</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 0.043024458</internalNodes>
          <leafValues>0.01940696 -0.7914293</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.005333864</internalNodes>
          <leafValues>-0.2554583 0.062922865</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.09644357</internalNodes>
          <leafValues>0.071160935 -0.2490951</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.019893903</internalNodes>
          <leafValues>-0.092213415 0.20302987</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.0066806856</internalNodes>
          <leafValues>-0.08399641 0.19518612</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.0058654547</internalNodes>
          <leafValues>-0.6374488 0.024738437</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.0002672309</internalNodes>
          <leafValues>0.22496861 -0.07445647</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.00031121104</internalNodes>
          <leafValues>-0.07995525 0.21529071</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.007048498</internalNodes>
          <leafValues>0.02795686 -0.6651931</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.2114903</internalNodes>
          <leafValues>0.749835 -0.027492883</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.56712437</internalNodes>
          <leafValues>0.47705993 -0.026120387</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.010427086</internalNodes>
          <leafValues>0.29080513 -0.05316964</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.00032033888</internalNodes>
          <leafValues>0.0814922 -0.21162541</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.7925439</internalNodes>
          <leafValues>-0.41423503 0.042523522</leafValues></_>
        <_>
          <internalNodes>0 -1 852 0.009913316</internalNodes>
          <leafValues>0.031408258 -0.4561693</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.056942806</internalNodes>
          <leafValues>-0.034016322 0.58864397</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.0030070646</internalNodes>
          <leafValues>0.038911067 -0.49497727</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.00037759705</internalNodes>
          <leafValues>-0.07667172 0.21220931</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.007002049</internalNodes>
          <leafValues>-0.18556838 0.083888255</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.012379238</internalNodes>
          <leafValues>0.02440707 -0.6124463</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.00017325125</internalNodes>
          <leafValues>-0.09129472 0.15794766</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.0021310197</internalNodes>
          <leafValues>-0.54967785 0.02931155</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.004683846</internalNodes>
          <leafValues>0.013968261 -0.7884521</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.0005315073</internalNodes>
          <leafValues>-0.05020565 0.31742647</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.0035970942</internalNodes>
          <leafValues>0.049646277 -0.36059907</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.015164903</internalNodes>
          <leafValues>-0.06460924 0.24103667</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.0077797202</internalNodes>
          <leafValues>0.21311368 -0.072379075</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.116474316</internalNodes>
          <leafValues>0.2611757 -0.07189963</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.00064814056</internalNodes>
          <leafValues>-0.055461463 0.27299875</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.013316633</internalNodes>
          <leafValues>0.18764107 -0.07602856</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 -0.026265398</internalNodes>
          <leafValues>0.20210667 -0.09040384</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.011357304</internalNodes>
          <leafValues>-0.25410238 0.06553724</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.041359253</internalNodes>
          <leafValues>0.22445318 -0.08469306</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.020517262</internalNodes>
          <leafValues>-0.04322107 0.3684862</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.0028048838</internalNodes>
          <leafValues>-0.32973447 0.050370574</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.0050604283</internalNodes>
          <leafValues>0.022074016 -0.5650008</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0003394779</internalNodes>
          <leafValues>0.1895705 -0.079285964</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.020629618</internalNodes>
          <leafValues>0.23616432 -0.06517818</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.0049062306</internalNodes>
          <leafValues>0.019933047 -0.8368467</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.023223054</internalNodes>
          <leafValues>-0.067525566 0.25533733</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.41763175</internalNodes>
          <leafValues>-0.017060628 0.7804231</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.007455406</internalNodes>
          <leafValues>0.06884976 -0.25389788</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.007300403</internalNodes>
          <leafValues>0.030029975 -0.40526</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.01913958</internalNodes>
          <leafValues>-0.07886965 0.17661972</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.0069323895</internalNodes>
          <leafValues>0.061510168 -0.24302812</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.00034226067</internalNodes>
          <leafValues>-0.06740001 0.22128491</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.003880254</internalNodes>
          <leafValues>0.03134514 -0.47380796</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.00054509134</internalNodes>
          <leafValues>0.28624806 -0.049841616</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.005438053</internalNodes>
          <leafValues>0.033809662 -0.42777523</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.0038078213</internalNodes>
          <leafValues>0.015390763 -0.84119165</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.0011826033</internalNodes>
          <leafValues>-0.11623432 0.122285224</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.014606746</internalNodes>
          <leafValues>-0.058461998 0.28305024</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 0.0025259822</internalNodes>
          <leafValues>0.049274266 -0.31928867</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00026957912</internalNodes>
          <leafValues>-0.17993595 0.08783841</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.0145888645</internalNodes>
          <leafValues>0.015156966 -0.8119521</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.012705091</internalNodes>
          <leafValues>-0.8071267 0.012402176</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.116161235</internalNodes>
          <leafValues>-0.035039257 0.43175712</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 0.0018201419</internalNodes>
          <leafValues>0.08184561 -0.18561389</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 0.00038484368</internalNodes>
          <leafValues>-0.05954985 0.24047914</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.0022497643</internalNodes>
          <leafValues>-0.5488563 0.026893966</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.010264502</internalNodes>
          <leafValues>0.028260227 -0.4242216</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.0005652422</internalNodes>
          <leafValues>0.30537373 -0.044563357</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.0072378414</internalNodes>
          <leafValues>0.021220447 -0.7004075</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -0.030252319</internalNodes>
          <leafValues>0.728841 -0.022368157</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.010399327</internalNodes>
          <leafValues>-0.25928372 0.056209456</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.15617599</internalNodes>
          <leafValues>0.81414044 -0.01934682</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0057794508</internalNodes>
          <leafValues>-0.33159745 0.042500015</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.040710673</internalNodes>
          <leafValues>0.61862785 -0.024308756</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 0.011291141</internalNodes>
          <leafValues>0.01954491 -0.7995922</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0006640076</internalNodes>
          <leafValues>-0.045735907 0.30595854</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.004254065</internalNodes>
          <leafValues>-0.614423 0.02251563</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -1.5695015e-05</internalNodes>
          <leafValues>-0.11204745 0.11178016</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 0.024708644</internalNodes>
          <leafValues>-0.0707652 0.1954637</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 -0.005860511</internalNodes>
          <leafValues>-0.7959119 0.015074989</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.007177769</internalNodes>
          <leafValues>0.027223315 -0.4225354</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.004512593</internalNodes>
          <leafValues>0.1858232 -0.06886693</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 0.0076624453</internalNodes>
          <leafValues>0.013847366 -0.8437108</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.1394032</internalNodes>
          <leafValues>-0.022474399 0.65925384</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.012923065</internalNodes>
          <leafValues>-0.59258294 0.024641857</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1491674</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 977 0.042145416</internalNodes>
          <leafValues>-0.32269365 0.17917982</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.09675895</internalNodes>
          <leafValues>-0.25748464 0.13873987</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.0028411103</internalNodes>
          <leafValues>0.13551947 -0.22795816</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.007526585</internalNodes>
          <leafValues>-0.2298357 0.1347538</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.006454488</internalNodes>
          <leafValues>-0.102726385 0.2223783</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.051811963</internalNodes>
          <leafValues>-0.14516838 0.22649726</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.010747541</internalNodes>
          <leafValues>0.2825829 -0.07287788</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.0054526757</internalNodes>
          <leafValues>-0.4296783 0.05408205</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.015480468</internalNodes>
          <leafValues>0.1971756 -0.11206535</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.022383014</internalNodes>
          <leafValues>-0.09503726 0.30109596</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.00040749158</internalNodes>
          <leafValues>0.13236262 -0.23411651</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.0006439581</internalNodes>
          <leafValues>-0.0735736 0.33253622</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.0078073507</internalNodes>
          <leafValues>-0.09648169 0.19282952</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.016832685</internalNodes>
          <leafValues>-0.077532925 0.2610888</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.01389133</internalNodes>
          <leafValues>-0.07005335 0.22121747</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.008401092</internalNodes>
          <leafValues>0.12699695 -0.20515588</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.19017148</internalNodes>
          <leafValues>-0.056291874 0.71350414</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.0037255292</internalNodes>
          <leafValues>-0.3322324 0.06325641</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.0037093938</internalNodes>
          <leafValues>-0.2754239 0.048020992</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.0016508288</internalNodes>
          <leafValues>0.08426358 -0.26156986</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.0005048292</internalNodes>
          <leafValues>0.30782866 -0.05136705</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.00027097494</internalNodes>
          <leafValues>0.2270353 -0.079569414</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 -0.00943783</internalNodes>
          <leafValues>-0.16708565 0.09309217</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.4800678</internalNodes>
          <leafValues>0.28673849 -0.060441155</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.0053501567</internalNodes>
          <leafValues>-0.11817254 0.14600955</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.016298613</internalNodes>
          <leafValues>0.256098 -0.07283551</leafValues></_>
        <_>
          <internalNodes>0 -1 513 4.512578e-05</internalNodes>
          <leafValues>-0.113645844 0.13278131</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.0016464158</internalNodes>
          <leafValues>0.072164506 -0.22295447</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.0031826384</internalNodes>
          <leafValues>-0.33765173 0.04459947</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.011279423</internalNodes>
          <leafValues>-0.06737927 0.24384229</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.011906607</internalNodes>
          <leafValues>0.23706415 -0.068009056</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.024732526</internalNodes>
          <leafValues>-0.07944674 0.19295965</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.0041582333</internalNodes>
          <leafValues>-0.59683746 0.023429912</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.008148951</internalNodes>
          <leafValues>-0.7086255 0.017898109</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.0003405335</internalNodes>
          <leafValues>-0.085395716 0.17366664</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.013428561</internalNodes>
          <leafValues>0.032445613 -0.47028032</leafValues></_>
        <_>
          <internalNodes>0 -1 768 6.578641e-05</internalNodes>
          <leafValues>-0.10138706 0.13829201</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.0028590816</internalNodes>
          <leafValues>0.04123894 -0.3647561</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0005177171</internalNodes>
          <leafValues>-0.053829588 0.28298804</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.059217893</internalNodes>
          <leafValues>0.025266655 -0.70892125</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.33542934</internalNodes>
          <leafValues>-0.5685147 0.01923683</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 0.0039644074</internalNodes>
          <leafValues>0.018994477 -0.63511306</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.006073109</internalNodes>
          <leafValues>-0.7864957 0.015396803</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.00040147395</internalNodes>
          <leafValues>0.21839777 -0.06474854</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0039790953</internalNodes>
          <leafValues>-0.6417224 0.022973616</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.034829505</internalNodes>
          <leafValues>-0.093707435 0.14560609</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0014073877</internalNodes>
          <leafValues>-0.13968273 0.10115771</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.0042712865</internalNodes>
          <leafValues>0.030566229 -0.42276356</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.0002945861</internalNodes>
          <leafValues>-0.06699507 0.2093621</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.009618741</internalNodes>
          <leafValues>0.023232324 -0.6297456</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.0031319964</internalNodes>
          <leafValues>0.037176616 -0.31695768</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.0012562783</internalNodes>
          <leafValues>-0.18971285 0.066340014</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.00051446387</internalNodes>
          <leafValues>0.24614356 -0.058036517</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 0.00035373267</internalNodes>
          <leafValues>-0.056694597 0.23137568</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.0019983898</internalNodes>
          <leafValues>0.043989394 -0.31371358</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.45715794</internalNodes>
          <leafValues>0.43890363 -0.02858663</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0081199715</internalNodes>
          <leafValues>-0.20334314 0.070999295</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.0004732198</internalNodes>
          <leafValues>0.12223787 -0.114691995</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.035335936</internalNodes>
          <leafValues>0.1581653 -0.09376189</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.029757533</internalNodes>
          <leafValues>-0.0565713 0.2530335</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.002345267</internalNodes>
          <leafValues>-0.16496773 0.08811924</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.19991952</internalNodes>
          <leafValues>0.7028949 -0.020896755</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.005502865</internalNodes>
          <leafValues>-0.57101494 0.028984217</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.1195464</internalNodes>
          <leafValues>-0.026065575 0.631762</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.0062443474</internalNodes>
          <leafValues>0.020165095 -0.8327658</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0047348263</internalNodes>
          <leafValues>-0.39895773 0.029016612</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.000923766</internalNodes>
          <leafValues>0.09235351 -0.15090671</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.013259208</internalNodes>
          <leafValues>-0.109665595 0.12607196</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.0004479947</internalNodes>
          <leafValues>0.24748063 -0.05605235</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0010793058</internalNodes>
          <leafValues>-0.15324031 0.09970133</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.0070616417</internalNodes>
          <leafValues>0.035368614 -0.41576436</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.021597497</internalNodes>
          <leafValues>0.2825715 -0.052415565</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.003322819</internalNodes>
          <leafValues>0.2626519 -0.047023244</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.008051097</internalNodes>
          <leafValues>-0.7165023 0.018588794</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.002547557</internalNodes>
          <leafValues>-0.09502587 0.14619108</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.003342724</internalNodes>
          <leafValues>-0.49893412 0.027939716</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.49045104</internalNodes>
          <leafValues>0.7935398 -0.018635072</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.0035036262</internalNodes>
          <leafValues>0.05444125 -0.28833407</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.45464098</internalNodes>
          <leafValues>-0.018780265 0.8578873</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 3.827503e-05</internalNodes>
          <leafValues>-0.10521916 0.14044909</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.29530296</internalNodes>
          <leafValues>-0.9123474 0.013461702</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.0045834165</internalNodes>
          <leafValues>0.097117834 -0.12750289</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.0058228206</internalNodes>
          <leafValues>0.06458555 -0.19805652</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.003989414</internalNodes>
          <leafValues>-0.2989125 0.042708494</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.009433463</internalNodes>
          <leafValues>-0.18068652 0.073956765</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.02301919</internalNodes>
          <leafValues>0.40703866 -0.045262605</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.00048004262</internalNodes>
          <leafValues>0.30346495 -0.043866154</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 0.0004418647</internalNodes>
          <leafValues>-0.06056292 0.21324262</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.0033154427</internalNodes>
          <leafValues>0.025375675 -0.5164033</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.028728656</internalNodes>
          <leafValues>-0.037330754 0.36044243</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.0020771923</internalNodes>
          <leafValues>0.01798597 -0.70692766</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.01662594</internalNodes>
          <leafValues>0.010893747 -0.9168352</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.0017713964</internalNodes>
          <leafValues>0.18501467 -0.069274984</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0022022184</internalNodes>
          <leafValues>-0.22308484 0.05987058</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.55017376</internalNodes>
          <leafValues>0.022493517 -0.5090818</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.34290123</internalNodes>
          <leafValues>0.698484 -0.022996202</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.00091992674</internalNodes>
          <leafValues>0.0817974 -0.16947557</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.40880764</internalNodes>
          <leafValues>-0.016816715 0.90405893</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.008270194</internalNodes>
          <leafValues>-0.043874945 0.279695</leafValues></_>
        <_>
          <internalNodes>0 -1 261 0.0016463605</internalNodes>
          <leafValues>-0.068389684 0.17545378</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0715252</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 250 0.23413664</internalNodes>
          <leafValues>-0.2580645 0.23929882</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.0056535807</internalNodes>
          <leafValues>0.11270156 -0.29307553</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.01963482</internalNodes>
          <leafValues>-0.18178767 0.14672072</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.017307423</internalNodes>
          <leafValues>-0.08139497 0.2748532</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0015677798</internalNodes>
          <leafValues>0.13953267 -0.16734964</leafValues></_>
        <_>
          <internalNodes>0 -1 647 -0.05697523</internalNodes>
          <leafValues>0.29578733 -0.086801134</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.009664189</internalNodes>
          <leafValues>0.25679737 -0.09890999</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.0043086885</internalNodes>
          <leafValues>-0.20898177 0.13301115</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0031158696</internalNodes>
          <leafValues>0.104393356 -0.18988734</leafValues></_>
        <_>
          <internalNodes>0 -1 752 0.007217114</internalNodes>
          <leafValues>0.0957934 -0.32557213</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.00094443065</internalNodes>
          <leafValues>0.082046345 -0.24832992</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.00041207782</internalNodes>
          <leafValues>0.2396891 -0.0827075</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 -0.0021527866</internalNodes>
          <leafValues>-0.26440787 0.075375035</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.00037847832</internalNodes>
          <leafValues>0.24281643 -0.076611094</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.002833525</internalNodes>
          <leafValues>0.050465092 -0.35545385</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.0059441524</internalNodes>
          <leafValues>0.032184996 -0.43770647</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.002365672</internalNodes>
          <leafValues>-0.17182179 0.09394341</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.015717993</internalNodes>
          <leafValues>0.2049162 -0.0771289</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.022620104</internalNodes>
          <leafValues>0.28373387 -0.055077165</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.0054277666</internalNodes>
          <leafValues>-0.5298725 0.030785147</leafValues></_>
        <_>
          <internalNodes>0 -1 764 0.0026474788</internalNodes>
          <leafValues>0.021119652 -0.66902626</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.00047758193</internalNodes>
          <leafValues>0.29204267 -0.05745338</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.046245813</internalNodes>
          <leafValues>-0.07424562 0.1904308</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.0069391495</internalNodes>
          <leafValues>-0.61451644 0.025929995</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -3.448058e-05</internalNodes>
          <leafValues>0.1550614 -0.086962625</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.015389101</internalNodes>
          <leafValues>0.038342945 -0.38979053</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.019105922</internalNodes>
          <leafValues>-0.58440375 0.022095129</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.0046775253</internalNodes>
          <leafValues>0.034965593 -0.3575202</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.089955375</internalNodes>
          <leafValues>-0.018141061 0.8618475</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.00067643425</internalNodes>
          <leafValues>-0.18287405 0.07866267</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.00042915193</internalNodes>
          <leafValues>-0.05677414 0.2653204</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.0022861362</internalNodes>
          <leafValues>-0.43414563 0.03281095</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.00048936304</internalNodes>
          <leafValues>-0.05093501 0.27782583</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.01883763</internalNodes>
          <leafValues>-0.2524922 0.052606575</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.0065963212</internalNodes>
          <leafValues>-0.34445795 0.041438308</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.0040002866</internalNodes>
          <leafValues>0.0404259 -0.31737518</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.013118656</internalNodes>
          <leafValues>0.42252108 -0.032866392</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.00062923355</internalNodes>
          <leafValues>0.11488683 -0.123120405</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.28260148</internalNodes>
          <leafValues>0.29905832 -0.052247696</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.019916007</internalNodes>
          <leafValues>0.18708116 -0.08372022</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.00021502987</internalNodes>
          <leafValues>-0.0709978 0.17915966</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.015800487</internalNodes>
          <leafValues>0.3287273 -0.039267913</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.001842238</internalNodes>
          <leafValues>-0.338126 0.041288044</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.03342042</internalNodes>
          <leafValues>-0.27766088 0.045550793</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.00039344962</internalNodes>
          <leafValues>0.2271838 -0.05831698</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.002691201</internalNodes>
          <leafValues>0.03172712 -0.43740547</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 0.00028796314</internalNodes>
          <leafValues>-0.06856993 0.19110182</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.0041329185</internalNodes>
          <leafValues>0.029364327 -0.4220149</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.008852289</internalNodes>
          <leafValues>-0.29616812 0.040628776</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.14535952</internalNodes>
          <leafValues>-0.34017056 0.035582688</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.005039661</internalNodes>
          <leafValues>-0.24888453 0.04777476</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 -0.000677833</internalNodes>
          <leafValues>0.0756992 -0.16717072</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.40393433</internalNodes>
          <leafValues>0.7781483 -0.016805071</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0065732594</internalNodes>
          <leafValues>0.18016946 -0.06951775</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.02226996</internalNodes>
          <leafValues>0.26554832 -0.052546054</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.04469184</internalNodes>
          <leafValues>0.6293115 -0.017597554</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.023305265</internalNodes>
          <leafValues>0.20112656 -0.06412195</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.04062254</internalNodes>
          <leafValues>-0.536453 0.028023798</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.00015399411</internalNodes>
          <leafValues>-0.07975446 0.16576272</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.0062151263</internalNodes>
          <leafValues>-0.282432 0.04654475</leafValues></_>
        <_>
          <internalNodes>0 -1 915 0.0051909825</internalNodes>
          <leafValues>0.0133187575 -0.7787612</leafValues></_>
        <_>
          <internalNodes>0 -1 800 0.0071730902</internalNodes>
          <leafValues>0.014770192 -0.6958099</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.0005705089</internalNodes>
          <leafValues>-0.054268986 0.24289308</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 0.003682461</internalNodes>
          <leafValues>0.018678823 -0.7234985</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.004636922</internalNodes>
          <leafValues>-0.5275735 0.019087045</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 0.011604315</internalNodes>
          <leafValues>-0.08587427 0.14660414</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.0122243995</internalNodes>
          <leafValues>-0.05990208 0.22602627</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.089295775</internalNodes>
          <leafValues>0.034961827 -0.4154115</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.021460868</internalNodes>
          <leafValues>0.28337425 -0.059281178</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.079907365</internalNodes>
          <leafValues>0.36188808 -0.032240156</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -4.671928e-05</internalNodes>
          <leafValues>0.10917544 -0.14788695</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.0005213228</internalNodes>
          <leafValues>-0.084461205 0.17426667</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.0046902196</internalNodes>
          <leafValues>0.11805579 -0.108332105</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.0017219223</internalNodes>
          <leafValues>-0.17770138 0.070468545</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.00038602785</internalNodes>
          <leafValues>-0.06020213 0.21555437</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0013989139</internalNodes>
          <leafValues>0.16790757 -0.07230259</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.0015943304</internalNodes>
          <leafValues>0.061904084 -0.21042961</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 0.0047007753</internalNodes>
          <leafValues>0.029337903 -0.43415764</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 3.4368568e-05</internalNodes>
          <leafValues>-0.09995465 0.12853867</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0015123374</internalNodes>
          <leafValues>-0.2805087 0.04023463</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -3.2851232e-05</internalNodes>
          <leafValues>0.13969597 -0.09490398</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.0010578507</internalNodes>
          <leafValues>0.2476613 -0.051348045</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.021727245</internalNodes>
          <leafValues>-0.5853718 0.020181118</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.0053251153</internalNodes>
          <leafValues>0.017279731 -0.6028646</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.0048889313</internalNodes>
          <leafValues>-0.33061293 0.031569883</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.00035440765</internalNodes>
          <leafValues>-0.053443916 0.22960575</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 -0.005465123</internalNodes>
          <leafValues>-0.66608816 0.017755032</leafValues></_>
        <_>
          <internalNodes>0 -1 731 0.00054125616</internalNodes>
          <leafValues>-0.040728413 0.29115042</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.003089523</internalNodes>
          <leafValues>-0.4180654 0.028190842</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0006103598</internalNodes>
          <leafValues>-0.048761524 0.25332877</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.0090216715</internalNodes>
          <leafValues>-0.71608233 0.01821503</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.03252235</internalNodes>
          <leafValues>0.32498533 -0.043043677</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 -0.0018404296</internalNodes>
          <leafValues>-0.20537178 0.069186404</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.0050464747</internalNodes>
          <leafValues>0.016668364 -0.75106376</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.007939057</internalNodes>
          <leafValues>-0.09741043 0.13547134</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 -0.004220921</internalNodes>
          <leafValues>-0.32006696 0.036566854</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.00052401284</internalNodes>
          <leafValues>-0.11712997 0.102121376</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.0028086435</internalNodes>
          <leafValues>0.027835626 -0.4438069</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 0.0019412285</internalNodes>
          <leafValues>0.040911682 -0.28309307</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 -0.00045560795</internalNodes>
          <leafValues>0.27323008 -0.04436838</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0505078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 399 0.17418164</internalNodes>
          <leafValues>-0.17299578 0.3238289</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.010410506</internalNodes>
          <leafValues>0.16853356 -0.24418153</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.01974789</internalNodes>
          <leafValues>0.22325484 -0.12115175</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.00587085</internalNodes>
          <leafValues>-0.5926607 -0.006532156</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0006164818</internalNodes>
          <leafValues>0.11015156 -0.16434321</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.10869038</internalNodes>
          <leafValues>-0.10570661 0.17122091</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.0038607093</internalNodes>
          <leafValues>-0.0633006 0.23913509</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0060513206</internalNodes>
          <leafValues>-0.09070075 0.22266768</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 0.009562264</internalNodes>
          <leafValues>-0.12109197 0.13599578</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.00012701326</internalNodes>
          <leafValues>0.17133819 -0.09487497</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.015135385</internalNodes>
          <leafValues>-0.06668893 0.25911558</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.015352275</internalNodes>
          <leafValues>-0.66581553 0.023005404</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.009858398</internalNodes>
          <leafValues>0.219791 -0.06495667</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.007241454</internalNodes>
          <leafValues>-0.35304332 0.042063978</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.00048979</internalNodes>
          <leafValues>-0.04690788 0.2804473</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.003407694</internalNodes>
          <leafValues>0.04202628 -0.3631554</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.113744125</internalNodes>
          <leafValues>0.67279637 -0.020494998</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.18750015</internalNodes>
          <leafValues>0.29856727 -0.04310429</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.06366148</internalNodes>
          <leafValues>0.14882593 -0.11302076</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.018368706</internalNodes>
          <leafValues>-0.32527214 0.03833516</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.00039553008</internalNodes>
          <leafValues>0.11526536 -0.1155935</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.0013477114</internalNodes>
          <leafValues>-0.15062334 0.09115379</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.025461968</internalNodes>
          <leafValues>-0.059243914 0.23204538</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.00027993537</internalNodes>
          <leafValues>-0.13427782 0.10955139</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.00034104005</internalNodes>
          <leafValues>0.2130938 -0.054312676</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.002847008</internalNodes>
          <leafValues>0.03986114 -0.29532132</leafValues></_>
        <_>
          <internalNodes>0 -1 896 0.00031325634</internalNodes>
          <leafValues>-0.07015038 0.1923202</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0036028945</internalNodes>
          <leafValues>-0.37637758 0.032460682</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.0004628742</internalNodes>
          <leafValues>-0.056540757 0.21568151</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0042219358</internalNodes>
          <leafValues>-0.2049668 0.0629289</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0017330428</internalNodes>
          <leafValues>0.095051065 -0.15438668</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.48553765</internalNodes>
          <leafValues>0.03172404 -0.43021613</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.0055614607</internalNodes>
          <leafValues>-0.20528996 0.06709847</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.00040010357</internalNodes>
          <leafValues>0.09375034 -0.16158518</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.0068207853</internalNodes>
          <leafValues>-0.35843822 0.03294213</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.0066972277</internalNodes>
          <leafValues>-0.21941468 0.057583068</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.0028482508</internalNodes>
          <leafValues>-0.26549155 0.045427617</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.013634969</internalNodes>
          <leafValues>0.37090924 -0.033815503</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.044986255</internalNodes>
          <leafValues>-0.5940324 0.028665414</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.00036681775</internalNodes>
          <leafValues>0.19163314 -0.07053398</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.008319251</internalNodes>
          <leafValues>-0.062078953 0.20577842</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.00295806</internalNodes>
          <leafValues>-0.32333195 0.04086109</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.017505148</internalNodes>
          <leafValues>0.18481962 -0.06565651</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.0029720587</internalNodes>
          <leafValues>-0.104622796 0.16221097</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 -0.0064291162</internalNodes>
          <leafValues>0.19801152 -0.063168235</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.13962418</internalNodes>
          <leafValues>0.66317606 -0.015421035</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.001922868</internalNodes>
          <leafValues>-0.29589626 0.044180866</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.003448111</internalNodes>
          <leafValues>-0.4872464 0.022014564</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.0030292463</internalNodes>
          <leafValues>-0.5326606 0.019249057</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.00071850733</internalNodes>
          <leafValues>-0.044901017 0.28243658</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.009105287</internalNodes>
          <leafValues>-0.41076496 0.031155873</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.022500481</internalNodes>
          <leafValues>0.2627802 -0.050521933</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0039855507</internalNodes>
          <leafValues>-0.5508346 0.027804837</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.00045893647</internalNodes>
          <leafValues>0.24436069 -0.054758422</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.0028325368</internalNodes>
          <leafValues>0.030548733 -0.4369233</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.026123</internalNodes>
          <leafValues>-0.028346792 0.47015938</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.006327509</internalNodes>
          <leafValues>0.09610528 -0.1295588</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.02311594</internalNodes>
          <leafValues>-0.09606416 0.16009729</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.010711269</internalNodes>
          <leafValues>0.24076314 -0.05789255</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.066478476</internalNodes>
          <leafValues>0.54983884 -0.023633894</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.004771514</internalNodes>
          <leafValues>-0.23033728 0.05578808</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.015123742</internalNodes>
          <leafValues>-0.6067756 0.0190161</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.00036588416</internalNodes>
          <leafValues>0.20493951 -0.06100069</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.007072624</internalNodes>
          <leafValues>0.064124875 -0.20609911</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.0025721937</internalNodes>
          <leafValues>-0.20889494 0.06345461</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.01562981</internalNodes>
          <leafValues>0.029363988 -0.4845205</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.0005214701</internalNodes>
          <leafValues>-0.06391055 0.19778615</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0018323308</internalNodes>
          <leafValues>0.03780886 -0.30539304</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.01836551</internalNodes>
          <leafValues>0.49825704 -0.02391098</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.004757125</internalNodes>
          <leafValues>-0.36127582 0.038844947</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.00015898704</internalNodes>
          <leafValues>-0.13146515 0.090445645</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 0.00024334874</internalNodes>
          <leafValues>-0.06384803 0.17406535</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.0024554832</internalNodes>
          <leafValues>0.043142755 -0.28545183</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.0004943601</internalNodes>
          <leafValues>0.23970239 -0.053634547</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.019897379</internalNodes>
          <leafValues>-0.09625352 0.12633026</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.006113188</internalNodes>
          <leafValues>0.014538379 -0.9426476</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.0008918148</internalNodes>
          <leafValues>-0.1501445 0.07831814</leafValues></_>
        <_>
          <internalNodes>0 -1 244 3.8652448e-05</internalNodes>
          <leafValues>-0.09704095 0.11778554</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.0025628428</internalNodes>
          <leafValues>-0.050031155 0.21967486</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.02263308</internalNodes>
          <leafValues>0.2101227 -0.05726379</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.07914345</internalNodes>
          <leafValues>0.054128747 -0.2368946</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 0.0026029442</internalNodes>
          <leafValues>0.04214307 -0.3090492</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.13651997</internalNodes>
          <leafValues>-0.044899695 0.28970033</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.005105515</internalNodes>
          <leafValues>-0.068002686 0.20085944</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 -0.17442963</internalNodes>
          <leafValues>0.8589513 -0.014313628</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.004590148</internalNodes>
          <leafValues>0.249169 -0.041337732</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.0035566485</internalNodes>
          <leafValues>-0.08128874 0.16352388</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.57677895</internalNodes>
          <leafValues>0.41816592 -0.030763386</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.5596205</internalNodes>
          <leafValues>0.6478552 -0.019300701</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.00039535816</internalNodes>
          <leafValues>0.2282152 -0.052154586</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.024179226</internalNodes>
          <leafValues>0.18226096 -0.066120245</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.022579696</internalNodes>
          <leafValues>-0.055970382 0.23627332</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.06410201</internalNodes>
          <leafValues>-0.0198082 0.6728983</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.003106529</internalNodes>
          <leafValues>-0.6895435 0.021421397</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.00077951944</internalNodes>
          <leafValues>0.09193048 -0.13329622</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0014378</internalNodes>
          <leafValues>-0.31859586 0.046719827</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.040384553</internalNodes>
          <leafValues>-0.31068972 0.040733088</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.0014344222</internalNodes>
          <leafValues>0.18376295 -0.06980538</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.0057996376</internalNodes>
          <leafValues>0.028330823 -0.43389168</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.011139888</internalNodes>
          <leafValues>0.018754736 -0.57634616</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1530375</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 327 -0.012643604</internalNodes>
          <leafValues>0.096361846 -0.39419588</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.0134272305</internalNodes>
          <leafValues>0.29963046 -0.12901746</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.014870234</internalNodes>
          <leafValues>0.17576483 -0.14846553</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.020361446</internalNodes>
          <leafValues>-0.13347596 0.14643236</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0951395</internalNodes>
          <leafValues>-0.0039367834 0.6349838</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.00553922</internalNodes>
          <leafValues>-0.28657904 0.059135154</leafValues></_>
        <_>
          <internalNodes>0 -1 715 0.005263871</internalNodes>
          <leafValues>-0.004800346 -0.38246566</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.00040681122</internalNodes>
          <leafValues>0.23994744 -0.062031914</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.017225359</internalNodes>
          <leafValues>-0.16976908 0.12793621</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.0025390584</internalNodes>
          <leafValues>-0.14490171 0.12368921</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.0017390436</internalNodes>
          <leafValues>0.12661293 -0.14433639</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0017645842</internalNodes>
          <leafValues>0.1874824 -0.10974836</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.011977597</internalNodes>
          <leafValues>-0.122406796 0.13991268</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.00042359554</internalNodes>
          <leafValues>-0.07083474 0.22692974</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.002247437</internalNodes>
          <leafValues>0.10928321 -0.15322146</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.0015132627</internalNodes>
          <leafValues>-0.12387132 0.13368705</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.108813256</internalNodes>
          <leafValues>0.96414185 -0.025614936</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.047912613</internalNodes>
          <leafValues>-0.024357751 0.4398322</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.0003293656</internalNodes>
          <leafValues>0.10191216 -0.1594586</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.0034480987</internalNodes>
          <leafValues>-0.26624802 0.05402309</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.14580436</internalNodes>
          <leafValues>-0.4577019 0.03498265</leafValues></_>
        <_>
          <internalNodes>0 -1 578 4.0872404e-05</internalNodes>
          <leafValues>-0.108342044 0.11831655</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 0.00034433737</internalNodes>
          <leafValues>-0.074306786 0.19287135</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.006493835</internalNodes>
          <leafValues>-0.25852168 0.06127124</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 0.00029329507</internalNodes>
          <leafValues>-0.07304989 0.18589866</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.026311677</internalNodes>
          <leafValues>-0.024346951 0.48054332</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.0069557475</internalNodes>
          <leafValues>0.03178087 -0.43006173</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.021344759</internalNodes>
          <leafValues>0.024476448 -0.46096885</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.023672441</internalNodes>
          <leafValues>0.31463954 -0.041490056</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.0074251955</internalNodes>
          <leafValues>-0.07567504 0.23269793</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.003435866</internalNodes>
          <leafValues>0.025183182 -0.5651984</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.029385656</internalNodes>
          <leafValues>0.26950252 -0.054664426</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.02216076</internalNodes>
          <leafValues>-0.02860972 0.41252792</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.009157196</internalNodes>
          <leafValues>0.024323395 -0.5854302</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.00031651423</internalNodes>
          <leafValues>0.20901467 -0.061013494</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.0032653946</internalNodes>
          <leafValues>0.04182377 -0.3957673</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.042757582</internalNodes>
          <leafValues>0.36229 -0.041201577</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.010005593</internalNodes>
          <leafValues>0.095174044 -0.1567011</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.009454412</internalNodes>
          <leafValues>-0.12006084 0.12209583</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.060465194</internalNodes>
          <leafValues>0.713417 -0.018889902</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.006426898</internalNodes>
          <leafValues>-0.62836915 0.025907494</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.002395182</internalNodes>
          <leafValues>0.089987084 -0.1490561</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.32315272</internalNodes>
          <leafValues>-0.017497621 0.72928876</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.037504755</internalNodes>
          <leafValues>-0.088225596 0.14143908</leafValues></_>
        <_>
          <internalNodes>0 -1 987 4.40191e-05</internalNodes>
          <leafValues>-0.083616436 0.14786448</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.475728</internalNodes>
          <leafValues>0.91997176 -0.01280186</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.008285275</internalNodes>
          <leafValues>-0.7561763 0.021507097</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.07490302</internalNodes>
          <leafValues>0.18535835 -0.070611484</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.00803508</internalNodes>
          <leafValues>-0.47371545 0.028135907</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.79605556</internalNodes>
          <leafValues>-0.8657784 0.0118529815</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.012006478</internalNodes>
          <leafValues>0.015434 -0.6264237</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 0.0029584502</internalNodes>
          <leafValues>0.016056484 -0.62662023</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.0004956627</internalNodes>
          <leafValues>0.2543311 -0.049199767</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 -0.0013654578</internalNodes>
          <leafValues>-0.08794971 0.14133862</leafValues></_>
        <_>
          <internalNodes>0 -1 937 0.016505921</internalNodes>
          <leafValues>-0.08942666 0.15575081</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.016530942</internalNodes>
          <leafValues>0.028578436 -0.37677172</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.0005108302</internalNodes>
          <leafValues>-0.09207526 0.14957023</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.0041166293</internalNodes>
          <leafValues>-0.5735141 0.024082707</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.0007187398</internalNodes>
          <leafValues>0.0655479 -0.17897879</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0023170712</internalNodes>
          <leafValues>-0.4124662 0.02913423</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 0.00055651536</internalNodes>
          <leafValues>-0.045347773 0.2653862</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.338324</internalNodes>
          <leafValues>-0.24326198 0.04946137</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.023633193</internalNodes>
          <leafValues>0.19817406 -0.06399544</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.032234713</internalNodes>
          <leafValues>-0.6756873 0.022496413</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 0.0020535886</internalNodes>
          <leafValues>0.026577394 -0.38266346</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.0024523865</internalNodes>
          <leafValues>-0.52583814 0.022111356</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.000545138</internalNodes>
          <leafValues>0.25501 -0.046816435</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0060023037</internalNodes>
          <leafValues>-0.21998145 0.052645717</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.08229653</internalNodes>
          <leafValues>0.6678816 -0.022511259</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.43285823</internalNodes>
          <leafValues>0.52348346 -0.017148094</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.00060512114</internalNodes>
          <leafValues>0.24753352 -0.040860333</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.0002640964</internalNodes>
          <leafValues>0.108749084 -0.102667645</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.001561459</internalNodes>
          <leafValues>0.099056765 -0.114309564</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.0081566395</internalNodes>
          <leafValues>0.034587324 -0.3385927</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.0018474731</internalNodes>
          <leafValues>-0.3736114 0.030552503</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.014385584</internalNodes>
          <leafValues>-0.038459513 0.2970268</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0020853237</internalNodes>
          <leafValues>0.04841552 -0.26634184</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.00032878207</internalNodes>
          <leafValues>0.19452094 -0.06008242</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0024696297</internalNodes>
          <leafValues>-0.41997018 0.030151945</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.008312117</internalNodes>
          <leafValues>-0.6850666 0.013288914</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.006440318</internalNodes>
          <leafValues>0.122459136 -0.093405224</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.006247986</internalNodes>
          <leafValues>-0.06836568 0.1770135</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.0068152277</internalNodes>
          <leafValues>0.017155861 -0.72928077</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.0006514188</internalNodes>
          <leafValues>-0.039279837 0.30001652</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.006895135</internalNodes>
          <leafValues>0.040445343 -0.29462704</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.08680229</internalNodes>
          <leafValues>-0.051998913 0.23156989</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.008707721</internalNodes>
          <leafValues>0.014334315 -0.7653465</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.020232867</internalNodes>
          <leafValues>0.21751183 -0.055968452</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.00012737386</internalNodes>
          <leafValues>-0.08864521 0.12902507</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.010300256</internalNodes>
          <leafValues>0.017728914 -0.67306745</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.22852293</internalNodes>
          <leafValues>-0.030229848 0.41621932</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.004368362</internalNodes>
          <leafValues>0.024077347 -0.4688113</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 3.0732386e-05</internalNodes>
          <leafValues>-0.08643719 0.1351257</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.0029621883</internalNodes>
          <leafValues>-0.0685529 0.16367292</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.004099965</internalNodes>
          <leafValues>-0.47403088 0.025548287</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 0.0053902557</internalNodes>
          <leafValues>0.021445071 -0.46329883</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.0049865255</internalNodes>
          <leafValues>-0.121636085 0.10046009</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.002130685</internalNodes>
          <leafValues>0.107113786 -0.11412955</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.003579298</internalNodes>
          <leafValues>-0.08342015 0.1571143</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0048854593</internalNodes>
          <leafValues>0.1747384 -0.068644114</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1770535</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 587 0.13278091</internalNodes>
          <leafValues>-0.16091175 0.3591772</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.0044602053</internalNodes>
          <leafValues>0.15216109 -0.22062801</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.02258154</internalNodes>
          <leafValues>0.27463457 -0.08387341</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.0049448926</internalNodes>
          <leafValues>-0.26687282 0.042858765</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.005697839</internalNodes>
          <leafValues>-0.45226228 0.05721372</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.006658409</internalNodes>
          <leafValues>-0.07882297 0.20945512</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.00031109853</internalNodes>
          <leafValues>-0.13035972 0.11324884</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.10012469</internalNodes>
          <leafValues>0.77949834 -0.021301107</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.0073780045</internalNodes>
          <leafValues>-0.27242935 0.067929596</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.017268613</internalNodes>
          <leafValues>-0.12704903 0.12522352</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.0045632073</internalNodes>
          <leafValues>-0.084749445 0.19557767</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.012905469</internalNodes>
          <leafValues>-0.070335604 0.21959877</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 -0.006167588</internalNodes>
          <leafValues>-0.29099306 0.03960203</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.016307347</internalNodes>
          <leafValues>-0.47831485 0.036145985</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.00040289867</internalNodes>
          <leafValues>0.25243858 -0.059336893</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.0037915704</internalNodes>
          <leafValues>0.026286336 -0.43697822</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.0111143775</internalNodes>
          <leafValues>-0.77100563 0.018629938</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.000287949</internalNodes>
          <leafValues>0.08667424 -0.15960646</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.013415663</internalNodes>
          <leafValues>-0.08180668 0.17773567</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 0.008752018</internalNodes>
          <leafValues>-0.10053299 0.16559106</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.00043421666</internalNodes>
          <leafValues>-0.057731863 0.22771738</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.0074632145</internalNodes>
          <leafValues>-0.20335291 0.06963865</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.002574121</internalNodes>
          <leafValues>0.071089484 -0.20572953</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.1397571</internalNodes>
          <leafValues>0.087334864 -0.18187691</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.0031596427</internalNodes>
          <leafValues>-0.13544129 0.11274511</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.029780045</internalNodes>
          <leafValues>-0.058361467 0.23988044</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.025355093</internalNodes>
          <leafValues>0.29457545 -0.06520879</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.003268296</internalNodes>
          <leafValues>0.04799267 -0.2909041</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00043308208</internalNodes>
          <leafValues>-0.05348623 0.27397054</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.0042815814</internalNodes>
          <leafValues>-0.5645791 0.024836188</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.00028330035</internalNodes>
          <leafValues>-0.07899558 0.16625194</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.011853013</internalNodes>
          <leafValues>0.03984767 -0.32371113</leafValues></_>
        <_>
          <internalNodes>0 -1 997 0.0047658454</internalNodes>
          <leafValues>0.040818866 -0.2927847</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.000335789</internalNodes>
          <leafValues>0.2098727 -0.06128981</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.009676827</internalNodes>
          <leafValues>-0.43933234 0.029453618</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.2174779</internalNodes>
          <leafValues>0.68244845 -0.020246185</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0068793953</internalNodes>
          <leafValues>-0.23492691 0.058344644</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.005856494</internalNodes>
          <leafValues>-0.5746215 0.015786901</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.40658596</internalNodes>
          <leafValues>-0.015926568 0.8344856</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.011124654</internalNodes>
          <leafValues>-0.07632848 0.15435354</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.015858771</internalNodes>
          <leafValues>0.16254087 -0.08702997</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.10440664</internalNodes>
          <leafValues>0.26274812 -0.046395276</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.00297955</internalNodes>
          <leafValues>0.13447356 -0.089456216</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.0050966768</internalNodes>
          <leafValues>0.027020305 -0.47041044</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.029401448</internalNodes>
          <leafValues>0.24567243 -0.05322513</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.004218991</internalNodes>
          <leafValues>-0.5443878 0.024200507</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.44324</internalNodes>
          <leafValues>0.8653126 -0.0155366715</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.00044138977</internalNodes>
          <leafValues>0.24396163 -0.049081627</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.002493064</internalNodes>
          <leafValues>-0.4180069 0.031719945</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.00024402975</internalNodes>
          <leafValues>0.13335647 -0.08424134</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.0029230008</internalNodes>
          <leafValues>-0.13910559 0.094070986</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.004246814</internalNodes>
          <leafValues>-0.527072 0.021891702</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.00030993274</internalNodes>
          <leafValues>-0.06534342 0.20195337</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.0025437041</internalNodes>
          <leafValues>-0.08025922 0.1614346</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.010727348</internalNodes>
          <leafValues>-0.5198875 0.02018357</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 0.0040579066</internalNodes>
          <leafValues>0.011924855 -0.8530251</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.00046160052</internalNodes>
          <leafValues>-0.060840633 0.19892274</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.037587054</internalNodes>
          <leafValues>0.3701508 -0.031840105</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.0034505639</internalNodes>
          <leafValues>-0.16358756 0.07764784</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.016713183</internalNodes>
          <leafValues>-0.1281045 0.091853626</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.0022665197</internalNodes>
          <leafValues>-0.15684758 0.07891346</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 -0.068385944</internalNodes>
          <leafValues>0.97096056 -0.014644413</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0052547683</internalNodes>
          <leafValues>0.02561559 -0.60168016</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.03611044</internalNodes>
          <leafValues>-0.06983857 0.17548992</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.000264694</internalNodes>
          <leafValues>0.16484803 -0.07130918</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.0032057422</internalNodes>
          <leafValues>0.079493344 -0.15963814</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.046379786</internalNodes>
          <leafValues>-0.2524984 0.05138545</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.00285759</internalNodes>
          <leafValues>0.050197482 -0.24514435</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -3.7923164e-05</internalNodes>
          <leafValues>0.14231236 -0.08036822</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.4681095</internalNodes>
          <leafValues>0.58897805 -0.019185182</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.66616213</internalNodes>
          <leafValues>-0.541648 0.02330913</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.12803319</internalNodes>
          <leafValues>0.84558886 -0.016971324</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.0009968954</internalNodes>
          <leafValues>0.25142875 -0.043189246</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.001426243</internalNodes>
          <leafValues>0.049155325 -0.23027082</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.03142041</internalNodes>
          <leafValues>-0.034771122 0.35308114</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.012724049</internalNodes>
          <leafValues>-0.118735336 0.11001899</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.3981589</internalNodes>
          <leafValues>-0.018054578 0.8045364</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.0005626258</internalNodes>
          <leafValues>-0.039439693 0.2581755</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0027164593</internalNodes>
          <leafValues>-0.2720277 0.044061057</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.0006920744</internalNodes>
          <leafValues>0.07627326 -0.15602401</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.032572046</internalNodes>
          <leafValues>-0.12794885 0.09074646</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.005770336</internalNodes>
          <leafValues>0.10605952 -0.12170399</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.032417238</internalNodes>
          <leafValues>-0.020727808 0.6510927</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.004714141</internalNodes>
          <leafValues>0.048883542 -0.28662172</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.00045777173</internalNodes>
          <leafValues>0.2654779 -0.05109313</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.006141859</internalNodes>
          <leafValues>0.3470791 -0.033181615</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.0027476754</internalNodes>
          <leafValues>-0.09945083 0.12278068</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.007500087</internalNodes>
          <leafValues>-0.07629044 0.21427359</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.00086384756</internalNodes>
          <leafValues>-0.18004328 0.07695559</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.0025147356</internalNodes>
          <leafValues>0.031801693 -0.385182</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.0004551169</internalNodes>
          <leafValues>-0.05180186 0.24831082</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.008077955</internalNodes>
          <leafValues>0.022593413 -0.5698359</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 0.00052670704</internalNodes>
          <leafValues>-0.049819507 0.2441571</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.010557419</internalNodes>
          <leafValues>0.01905093 -0.68917876</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.0863124</internalNodes>
          <leafValues>0.53715473 -0.025012411</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.005723236</internalNodes>
          <leafValues>0.030359259 -0.46297967</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.008574102</internalNodes>
          <leafValues>-0.6318829 0.014566831</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.004101523</internalNodes>
          <leafValues>0.01024835 -0.9652799</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.029766634</internalNodes>
          <leafValues>0.26364872 -0.04642275</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.007614401</internalNodes>
          <leafValues>-0.10861178 0.10285723</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1073323</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 483 -0.0042354893</internalNodes>
          <leafValues>0.13256851 -0.26640317</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.012061459</internalNodes>
          <leafValues>0.22071178 -0.16034736</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.036964726</internalNodes>
          <leafValues>0.18229163 -0.117372</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0066423924</internalNodes>
          <leafValues>0.12649415 -0.1826953</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 0.0038269567</internalNodes>
          <leafValues>0.06711538 -0.3844667</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.055103093</internalNodes>
          <leafValues>-0.093008384 0.3226615</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.008052569</internalNodes>
          <leafValues>0.09567873 -0.28155515</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.009064639</internalNodes>
          <leafValues>-0.45135063 -0.012798864</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.0009222425</internalNodes>
          <leafValues>0.1643984 -0.090230316</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.01409946</internalNodes>
          <leafValues>-0.18748751 0.08494701</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.017007625</internalNodes>
          <leafValues>-0.041541006 0.35834754</leafValues></_>
        <_>
          <internalNodes>0 -1 933 -0.00038335778</internalNodes>
          <leafValues>0.056586042 -0.26419693</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.0010429698</internalNodes>
          <leafValues>0.103797056 -0.13567339</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.018579673</internalNodes>
          <leafValues>0.048434593 -0.29769132</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.0003734292</internalNodes>
          <leafValues>0.23129752 -0.07333865</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.028979044</internalNodes>
          <leafValues>-0.07384424 0.17773436</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.0038195853</internalNodes>
          <leafValues>-0.23181751 0.06436682</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.010309884</internalNodes>
          <leafValues>0.28015137 -0.044712048</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.003300818</internalNodes>
          <leafValues>-0.28518644 0.051539827</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.00056757807</internalNodes>
          <leafValues>-0.051462024 0.25239444</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.00040202844</internalNodes>
          <leafValues>-0.057484504 0.24399485</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.010798792</internalNodes>
          <leafValues>-0.06567232 0.19822736</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.009367115</internalNodes>
          <leafValues>0.01677697 -0.6966034</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.00045676407</internalNodes>
          <leafValues>0.21480694 -0.058856945</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.0026549762</internalNodes>
          <leafValues>-0.18186511 0.07430065</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.5621207</internalNodes>
          <leafValues>0.50509465 -0.03352394</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.0183739</internalNodes>
          <leafValues>-0.05983059 0.20321685</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 3.352684e-05</internalNodes>
          <leafValues>-0.1106052 0.11089358</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.0033093235</internalNodes>
          <leafValues>-0.09330767 0.13483898</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.003351714</internalNodes>
          <leafValues>0.049739 -0.23984323</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.020843443</internalNodes>
          <leafValues>0.020076912 -0.6610589</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.004000711</internalNodes>
          <leafValues>0.17244826 -0.07162241</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.033084475</internalNodes>
          <leafValues>-0.6816199 0.016727295</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.055660903</internalNodes>
          <leafValues>-0.033331323 0.41456762</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.007485618</internalNodes>
          <leafValues>0.31145597 -0.040158343</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.0028796173</internalNodes>
          <leafValues>0.14774887 -0.0848546</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.29525653</internalNodes>
          <leafValues>0.036689486 -0.38968793</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.005608969</internalNodes>
          <leafValues>-1. 0.009966634</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.0039716503</internalNodes>
          <leafValues>0.011995734 -0.7618304</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.0003245115</internalNodes>
          <leafValues>0.18339406 -0.06776774</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 0.0036588553</internalNodes>
          <leafValues>0.02132414 -0.56824934</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.005715942</internalNodes>
          <leafValues>0.18372817 -0.06588338</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.06365075</internalNodes>
          <leafValues>0.40472755 -0.030750388</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.031981595</internalNodes>
          <leafValues>0.1922006 -0.061369173</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0021597864</internalNodes>
          <leafValues>-0.19110839 0.064221546</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0003574642</internalNodes>
          <leafValues>0.1986024 -0.056667507</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.005178028</internalNodes>
          <leafValues>-0.78254384 0.015864722</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.035406593</internalNodes>
          <leafValues>0.85460055 -0.016864948</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.008337298</internalNodes>
          <leafValues>-0.18277779 0.07241909</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0002781019</internalNodes>
          <leafValues>0.051637188 -0.22128323</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.18744795</internalNodes>
          <leafValues>-0.021174727 0.655187</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.0041539595</internalNodes>
          <leafValues>0.11487672 -0.111356534</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.10418223</internalNodes>
          <leafValues>0.80750567 -0.019777782</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.0027985196</internalNodes>
          <leafValues>-0.281598 0.045964092</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.00033078948</internalNodes>
          <leafValues>-0.05972698 0.20177136</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.003753095</internalNodes>
          <leafValues>-0.82905763 0.014372768</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.008008544</internalNodes>
          <leafValues>0.016365236 -0.5875078</leafValues></_>
        <_>
          <internalNodes>0 -1 822 0.00050660566</internalNodes>
          <leafValues>-0.048892748 0.24726771</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.0012335877</internalNodes>
          <leafValues>-0.17515482 0.07119495</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.0019510605</internalNodes>
          <leafValues>0.052435607 -0.22214086</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.01623169</internalNodes>
          <leafValues>-0.03640934 0.29502973</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.0035665818</internalNodes>
          <leafValues>0.16847424 -0.068641566</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0068518035</internalNodes>
          <leafValues>0.0102117555 -0.79784334</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.04277333</internalNodes>
          <leafValues>0.007964618 -0.9851083</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 0.0043020835</internalNodes>
          <leafValues>0.016494168 -0.5195399</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -3.3026365e-05</internalNodes>
          <leafValues>0.1450492 -0.07626145</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 3.3047392e-05</internalNodes>
          <leafValues>-0.08309506 0.1324529</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.0026439037</internalNodes>
          <leafValues>-0.49639493 0.023619197</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00044459116</internalNodes>
          <leafValues>0.21628639 -0.053643133</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 0.0041918987</internalNodes>
          <leafValues>0.03828776 -0.32564119</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00050168904</internalNodes>
          <leafValues>0.17309126 -0.065587185</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.22101465</internalNodes>
          <leafValues>-0.015803305 0.67651534</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.0038179974</internalNodes>
          <leafValues>0.04562629 -0.32240468</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.011583546</internalNodes>
          <leafValues>0.011863705 -0.7305044</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.0021248201</internalNodes>
          <leafValues>-0.07944117 0.17800254</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.0035407934</internalNodes>
          <leafValues>-0.2445193 0.04590222</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.002475251</internalNodes>
          <leafValues>0.09650215 -0.13127393</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.010708947</internalNodes>
          <leafValues>-0.053393893 0.23805372</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.0035120533</internalNodes>
          <leafValues>0.028743856 -0.4555658</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.0032789651</internalNodes>
          <leafValues>0.15485927 -0.07811335</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.004838524</internalNodes>
          <leafValues>-0.3594427 0.03376972</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 -0.0006229859</internalNodes>
          <leafValues>0.3018734 -0.038180336</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0024222932</internalNodes>
          <leafValues>-0.29023948 0.038643204</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 0.00034662726</internalNodes>
          <leafValues>-0.058486745 0.18477166</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 0.0022336524</internalNodes>
          <leafValues>0.029769704 -0.37796295</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.00043658522</internalNodes>
          <leafValues>-0.08664524 0.12679069</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.004574977</internalNodes>
          <leafValues>0.02836295 -0.3523624</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.18933225</internalNodes>
          <leafValues>-0.019378481 0.6792927</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.0036325513</internalNodes>
          <leafValues>0.018880734 -0.6905598</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.017345067</internalNodes>
          <leafValues>-0.057004016 0.1885718</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.028926264</internalNodes>
          <leafValues>-0.054540355 0.24631973</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.029355109</internalNodes>
          <leafValues>0.012603632 -0.8874664</leafValues></_>
        <_>
          <internalNodes>0 -1 834 0.00045572163</internalNodes>
          <leafValues>-0.054399528 0.20456406</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.00039222307</internalNodes>
          <leafValues>0.20309441 -0.05244557</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.0037516505</internalNodes>
          <leafValues>0.02796568 -0.41480926</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.010069085</internalNodes>
          <leafValues>-0.04754514 0.25455755</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 0.0014972277</internalNodes>
          <leafValues>0.043751612 -0.28169492</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.0006726063</internalNodes>
          <leafValues>0.1701016 -0.06622398</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 0.008434439</internalNodes>
          <leafValues>0.053118534 -0.23037028</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 3.552792e-05</internalNodes>
          <leafValues>-0.09456624 0.1310777</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects><_>0 0 2 4 -1.</_><_>0 0 1 2 2.</_><_>1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 8 -1.</_><_>0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 10 -1.</_><_>0 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 12 -1.</_><_>0 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 3 -1.</_><_>2 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 8 -1.</_><_>0 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 10 -1.</_><_>0 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 1 -1.</_><_>3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 2 -1.</_><_>3 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 8 -1.</_><_>0 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 7 -1.</_><_>3 0 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 1 -1.</_><_>4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 2 -1.</_><_>4 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 5 2 -1.</_><_>0 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 15 24 -1.</_><_>5 0 5 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 16 -1.</_><_>6 0 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 12 -1.</_><_>8 0 8 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 15 -1.</_><_>8 0 8 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 22 -1.</_><_>8 0 8 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 9 4 -1.</_><_>0 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 22 -1.</_><_>0 0 11 11 2.</_><_>11 11 11 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 16 -1.</_><_>0 0 12 8 2.</_><_>12 8 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 16 24 -1.</_><_>0 12 16 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 21 6 -1.</_><_>0 2 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 6 -1.</_><_>0 2 22 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>0 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 6 -1.</_><_>0 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 4 -1.</_><_>2 1 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 6 -1.</_><_>2 1 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 3 18 -1.</_><_>0 10 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 10 12 -1.</_><_>0 1 5 6 2.</_><_>5 7 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 15 11 -1.</_><_>5 1 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 12 2 -1.</_><_>6 1 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 21 8 -1.</_><_>7 1 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 14 -1.</_><_>8 1 8 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 19 6 -1.</_><_>0 3 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 21 12 -1.</_><_>0 5 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 3 -1.</_><_>0 2 24 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 9 -1.</_><_>0 4 24 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 2 -1.</_><_>0 2 1 1 2.</_><_>1 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 1 -1.</_><_>2 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 8 -1.</_><_>0 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 5 -1.</_><_>2 2 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 2 -1.</_><_>3 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 4 -1.</_><_>3 2 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 9 14 -1.</_><_>3 2 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 8 6 -1.</_><_>0 2 4 3 2.</_><_>4 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 12 -1.</_><_>0 8 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 14 -1.</_><_>0 9 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 8 10 -1.</_><_>0 7 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 6 -1.</_><_>0 4 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 3 2 -1.</_><_>1 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 3 -1.</_><_>1 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 1 6 -1.</_><_>0 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 8 -1.</_><_>0 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 9 12 -1.</_><_>3 3 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 18 -1.</_><_>4 3 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 20 -1.</_><_>4 3 4 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 12 -1.</_><_>0 3 6 6 2.</_><_>6 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 7 2 -1.</_><_>0 4 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 16 6 -1.</_><_>0 3 8 3 2.</_><_>8 6 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 8 15 -1.</_><_>0 8 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 7 -1.</_><_>8 3 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 9 -1.</_><_>8 3 8 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 13 -1.</_><_>8 3 8 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 22 21 -1.</_><_>0 10 22 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 20 -1.</_><_>0 13 24 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 5 -1.</_><_>1 4 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 8 -1.</_><_>1 4 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 12 -1.</_><_>0 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 12 -1.</_><_>2 4 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 12 10 -1.</_><_>4 4 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 14 18 -1.</_><_>0 4 7 9 2.</_><_>7 13 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 14 9 -1.</_><_>0 7 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 20 3 -1.</_><_>0 5 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 6 -1.</_><_>1 5 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 1 12 -1.</_><_>0 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 10 -1.</_><_>0 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 11 -1.</_><_>2 5 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 12 -1.</_><_>2 5 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 3 -1.</_><_>3 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 9 13 -1.</_><_>3 5 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 8 -1.</_><_>4 5 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 15 -1.</_><_>4 5 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 2 -1.</_><_>8 5 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 8 -1.</_><_>8 5 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 8 -1.</_><_>0 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 9 -1.</_><_>3 6 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 12 -1.</_><_>3 6 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 15 -1.</_><_>3 6 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 8 11 -1.</_><_>4 6 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 12 8 -1.</_><_>0 6 6 4 2.</_><_>6 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 14 8 -1.</_><_>0 6 7 4 2.</_><_>7 10 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 2 1 -1.</_><_>1 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 1 10 -1.</_><_>0 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 3 8 -1.</_><_>1 7 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 3 4 -1.</_><_>0 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 9 12 -1.</_><_>3 7 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 20 2 -1.</_><_>0 7 10 1 2.</_><_>10 8 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 11 6 -1.</_><_>0 9 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 24 17 -1.</_><_>12 7 12 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 23 3 -1.</_><_>0 8 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 1 14 -1.</_><_>0 15 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 2 14 -1.</_><_>0 8 1 7 2.</_><_>1 15 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 2 8 -1.</_><_>1 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 9 -1.</_><_>2 8 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 4 4 -1.</_><_>0 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 12 15 -1.</_><_>4 8 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 12 6 -1.</_><_>0 8 6 3 2.</_><_>6 11 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 12 12 -1.</_><_>0 12 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 24 16 -1.</_><_>0 8 12 8 2.</_><_>12 16 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 19 12 -1.</_><_>0 12 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 8 9 -1.</_><_>4 9 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 10 11 -1.</_><_>5 9 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 8 -1.</_><_>8 9 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 22 14 -1.</_><_>0 9 11 7 2.</_><_>11 16 11 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 19 12 -1.</_><_>0 13 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 3 14 -1.</_><_>1 10 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 9 4 -1.</_><_>3 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 9 11 -1.</_><_>3 10 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 12 10 -1.</_><_>4 10 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 14 14 -1.</_><_>7 10 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 24 6 -1.</_><_>0 12 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 2 4 -1.</_><_>0 11 1 2 2.</_><_>1 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 2 9 -1.</_><_>1 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 6 9 -1.</_><_>2 11 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 9 6 -1.</_><_>3 11 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 6 7 -1.</_><_>3 11 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 9 11 -1.</_><_>3 11 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 8 12 -1.</_><_>0 12 4 6 2.</_><_>4 18 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 7 -1.</_><_>8 12 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 11 -1.</_><_>8 12 8 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 12 -1.</_><_>8 12 8 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 3 10 -1.</_><_>1 13 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 6 4 -1.</_><_>2 13 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 15 8 -1.</_><_>5 13 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 18 3 -1.</_><_>6 13 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 2 2 -1.</_><_>0 14 1 1 2.</_><_>1 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 6 1 -1.</_><_>3 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 21 2 -1.</_><_>7 14 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 22 8 -1.</_><_>0 14 11 4 2.</_><_>11 18 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 23 10 -1.</_><_>0 19 23 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 24 4 -1.</_><_>8 15 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 12 3 -1.</_><_>6 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 1 6 -1.</_><_>0 20 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 9 6 -1.</_><_>3 17 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 4 -1.</_><_>0 20 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 2 -1.</_><_>0 19 1 1 2.</_><_>1 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 4 2 -1.</_><_>2 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 4 -1.</_><_>0 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 5 3 -1.</_><_>0 20 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 4 1 -1.</_><_>2 20 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 2 4 -1.</_><_>0 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 3 4 -1.</_><_>0 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 2 3 -1.</_><_>0 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 3 -1.</_><_>2 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 6 3 -1.</_><_>2 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 2 2 -1.</_><_>1 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 2 -1.</_><_>0 22 3 1 2.</_><_>3 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 17 2 -1.</_><_>0 23 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 3 1 -1.</_><_>1 23 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 4 1 -1.</_><_>2 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 6 1 -1.</_><_>3 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 8 1 -1.</_><_>4 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 1 4 -1.</_><_>1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 3 5 -1.</_><_>2 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 4 5 -1.</_><_>3 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 8 1 -1.</_><_>5 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 10 14 -1.</_><_>1 0 5 7 2.</_><_>6 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 6 -1.</_><_>1 0 6 3 2.</_><_>7 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 14 -1.</_><_>8 0 7 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 15 -1.</_><_>8 0 7 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 20 20 -1.</_><_>1 0 10 10 2.</_><_>11 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 19 2 -1.</_><_>1 1 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 19 15 -1.</_><_>1 5 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 6 -1.</_><_>1 2 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 9 -1.</_><_>1 3 21 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 6 14 -1.</_><_>1 1 3 7 2.</_><_>4 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 15 7 -1.</_><_>6 1 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 10 14 -1.</_><_>1 1 5 7 2.</_><_>6 8 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 21 17 -1.</_><_>8 1 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 17 6 -1.</_><_>1 3 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 21 2 -1.</_><_>1 2 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 22 12 -1.</_><_>1 5 22 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 2 3 -1.</_><_>2 2 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 6 6 -1.</_><_>1 2 3 3 2.</_><_>4 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 6 14 -1.</_><_>1 2 3 7 2.</_><_>4 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 14 16 -1.</_><_>8 2 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 9 12 -1.</_><_>1 6 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 11 6 -1.</_><_>1 4 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 9 9 -1.</_><_>4 3 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 8 6 -1.</_><_>1 3 4 3 2.</_><_>5 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 8 8 -1.</_><_>1 3 4 4 2.</_><_>5 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 8 4 -1.</_><_>1 5 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 21 14 -1.</_><_>1 10 21 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 23 9 -1.</_><_>1 6 23 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 3 4 -1.</_><_>2 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 6 14 -1.</_><_>3 4 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 4 18 -1.</_><_>1 10 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 10 6 -1.</_><_>1 4 5 3 2.</_><_>6 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 10 10 -1.</_><_>1 4 5 5 2.</_><_>6 9 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 10 18 -1.</_><_>1 4 5 9 2.</_><_>6 13 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 14 6 -1.</_><_>1 4 7 3 2.</_><_>8 7 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 14 9 -1.</_><_>1 7 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 22 12 -1.</_><_>1 10 22 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 2 10 -1.</_><_>1 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 6 8 -1.</_><_>3 5 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 6 8 -1.</_><_>1 5 3 4 2.</_><_>4 9 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 5 12 -1.</_><_>1 11 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 10 16 -1.</_><_>1 5 5 8 2.</_><_>6 13 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 14 6 -1.</_><_>1 5 7 3 2.</_><_>8 8 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 9 6 -1.</_><_>1 7 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 8 6 -1.</_><_>1 6 4 3 2.</_><_>5 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 5 4 -1.</_><_>1 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 21 17 -1.</_><_>8 6 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 19 18 -1.</_><_>1 15 19 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 3 6 -1.</_><_>2 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 2 14 -1.</_><_>1 7 1 7 2.</_><_>2 14 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 18 6 -1.</_><_>1 7 9 3 2.</_><_>10 10 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 10 12 -1.</_><_>1 8 5 6 2.</_><_>6 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 17 12 -1.</_><_>1 12 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 4 4 -1.</_><_>1 9 2 2 2.</_><_>3 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 6 6 -1.</_><_>1 12 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 3 1 -1.</_><_>2 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 2 2 -1.</_><_>1 10 1 1 2.</_><_>2 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 6 8 -1.</_><_>3 10 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 12 10 -1.</_><_>5 10 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 2 1 -1.</_><_>2 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 15 10 -1.</_><_>6 11 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 21 1 -1.</_><_>8 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 8 6 -1.</_><_>1 14 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 19 12 -1.</_><_>1 17 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 9 8 -1.</_><_>4 12 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 10 8 -1.</_><_>1 12 5 4 2.</_><_>6 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 10 8 -1.</_><_>1 13 5 4 2.</_><_>6 17 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 3 2 -1.</_><_>2 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 15 9 -1.</_><_>6 14 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 17 3 -1.</_><_>1 16 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 9 4 -1.</_><_>4 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 18 8 -1.</_><_>7 16 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 10 6 -1.</_><_>1 17 5 3 2.</_><_>6 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 18 4 1 -1.</_><_>3 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 2 2 -1.</_><_>1 20 1 1 2.</_><_>2 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 2 2 -1.</_><_>1 21 1 1 2.</_><_>2 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 1 2 -1.</_><_>1 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 23 4 1 -1.</_><_>3 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 3 6 -1.</_><_>2 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 4 -1.</_><_>2 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 16 6 -1.</_><_>2 2 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 18 18 -1.</_><_>2 6 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 20 15 -1.</_><_>2 5 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 3 3 -1.</_><_>2 2 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 10 6 -1.</_><_>2 1 5 3 2.</_><_>7 4 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 21 11 -1.</_><_>9 1 7 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 19 22 -1.</_><_>2 12 19 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 20 16 -1.</_><_>2 9 20 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 3 1 -1.</_><_>3 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 8 6 -1.</_><_>2 2 4 3 2.</_><_>6 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 18 10 -1.</_><_>8 2 6 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 16 16 -1.</_><_>2 10 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 19 22 -1.</_><_>2 13 19 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 2 10 -1.</_><_>2 3 1 5 2.</_><_>3 8 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 6 8 -1.</_><_>2 3 3 4 2.</_><_>5 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 7 12 -1.</_><_>2 7 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 15 16 -1.</_><_>2 11 15 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 20 14 -1.</_><_>2 10 20 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 21 18 -1.</_><_>2 12 21 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 5 15 -1.</_><_>2 9 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 14 19 -1.</_><_>9 4 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 18 9 -1.</_><_>2 7 18 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 8 18 -1.</_><_>6 5 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 12 2 -1.</_><_>8 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 18 15 -1.</_><_>8 6 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 2 2 -1.</_><_>2 7 1 1 2.</_><_>3 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 21 16 -1.</_><_>2 16 21 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 3 15 -1.</_><_>3 9 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 3 12 -1.</_><_>2 13 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 19 14 -1.</_><_>2 17 19 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 21 14 -1.</_><_>2 17 21 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 2 4 -1.</_><_>2 11 1 2 2.</_><_>3 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 4 4 -1.</_><_>2 11 2 2 2.</_><_>4 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 19 3 -1.</_><_>2 12 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 6 2 -1.</_><_>4 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 4 10 -1.</_><_>2 12 2 5 2.</_><_>4 17 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 8 9 -1.</_><_>6 12 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 20 12 -1.</_><_>2 18 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 2 1 -1.</_><_>3 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 10 6 -1.</_><_>2 13 5 3 2.</_><_>7 16 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 12 8 -1.</_><_>2 14 6 4 2.</_><_>8 18 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 10 6 -1.</_><_>7 15 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 3 1 -1.</_><_>3 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 18 2 -1.</_><_>2 17 9 1 2.</_><_>11 18 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 18 3 -1.</_><_>8 18 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 20 2 -1.</_><_>2 20 10 1 2.</_><_>12 21 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 18 4 -1.</_><_>2 22 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 20 3 -1.</_><_>2 21 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 2 2 -1.</_><_>2 22 1 1 2.</_><_>3 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 6 1 -1.</_><_>4 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 23 4 1 -1.</_><_>4 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 4 2 -1.</_><_>3 0 2 1 2.</_><_>5 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 16 16 -1.</_><_>3 0 8 8 2.</_><_>11 8 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 20 2 -1.</_><_>13 0 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 12 12 -1.</_><_>7 1 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 10 6 -1.</_><_>3 1 5 3 2.</_><_>8 4 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 19 6 -1.</_><_>3 3 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 20 9 -1.</_><_>3 4 20 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 3 21 -1.</_><_>4 2 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 10 10 -1.</_><_>3 2 5 5 2.</_><_>8 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 12 6 -1.</_><_>3 2 6 3 2.</_><_>9 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 9 12 -1.</_><_>6 3 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 6 20 -1.</_><_>3 13 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 12 18 -1.</_><_>9 3 6 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 7 9 -1.</_><_>3 6 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 2 2 -1.</_><_>3 4 1 1 2.</_><_>4 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 1 14 -1.</_><_>3 11 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 5 6 -1.</_><_>3 6 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 10 12 -1.</_><_>3 4 5 6 2.</_><_>8 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 2 2 -1.</_><_>3 5 1 1 2.</_><_>4 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 2 3 -1.</_><_>4 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 18 3 -1.</_><_>9 6 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 18 4 -1.</_><_>9 6 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 2 1 -1.</_><_>4 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 21 8 -1.</_><_>10 8 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 18 2 -1.</_><_>3 8 9 1 2.</_><_>12 9 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 4 5 -1.</_><_>5 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 12 15 -1.</_><_>9 9 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 10 3 -1.</_><_>3 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 18 4 -1.</_><_>3 12 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 21 13 -1.</_><_>10 11 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 4 1 -1.</_><_>5 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 19 8 -1.</_><_>3 17 19 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 20 8 -1.</_><_>3 17 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 6 2 -1.</_><_>5 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 6 2 -1.</_><_>3 14 3 1 2.</_><_>6 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 18 5 -1.</_><_>9 14 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 18 10 -1.</_><_>3 19 18 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 9 5 -1.</_><_>6 15 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 10 8 -1.</_><_>3 15 5 4 2.</_><_>8 19 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 6 4 -1.</_><_>5 18 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 10 4 -1.</_><_>3 18 5 2 2.</_><_>8 20 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 13 6 -1.</_><_>3 20 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 2 2 -1.</_><_>3 19 1 1 2.</_><_>4 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 4 4 -1.</_><_>3 21 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 4 4 -1.</_><_>3 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 20 4 -1.</_><_>3 22 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 22 2 2 -1.</_><_>3 22 1 1 2.</_><_>4 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 1 3 -1.</_><_>4 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 4 4 -1.</_><_>4 0 2 2 2.</_><_>6 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 9 12 -1.</_><_>7 0 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 4 18 -1.</_><_>4 6 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 10 5 -1.</_><_>9 0 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 15 13 -1.</_><_>9 0 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 18 1 -1.</_><_>10 0 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 12 18 -1.</_><_>4 0 6 9 2.</_><_>10 9 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 18 1 -1.</_><_>13 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 2 -1.</_><_>4 1 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 6 -1.</_><_>4 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 12 -1.</_><_>4 4 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 16 2 -1.</_><_>4 1 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 7 22 -1.</_><_>4 12 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 13 6 -1.</_><_>4 3 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 16 6 -1.</_><_>4 3 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 16 16 -1.</_><_>4 10 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 19 22 -1.</_><_>4 13 19 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 4 2 -1.</_><_>4 4 2 1 2.</_><_>6 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 3 3 -1.</_><_>4 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 16 20 -1.</_><_>4 14 16 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 18 18 -1.</_><_>4 13 18 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 4 3 -1.</_><_>4 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 18 2 -1.</_><_>4 6 9 1 2.</_><_>13 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 16 18 -1.</_><_>4 15 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 7 16 12 -1.</_><_>4 11 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 2 8 -1.</_><_>4 8 1 4 2.</_><_>5 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 4 4 -1.</_><_>4 8 2 2 2.</_><_>6 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 2 6 -1.</_><_>4 9 1 3 2.</_><_>5 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 20 8 -1.</_><_>4 9 10 4 2.</_><_>14 13 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 9 4 -1.</_><_>4 13 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 3 3 -1.</_><_>5 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 6 4 -1.</_><_>4 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 14 2 -1.</_><_>4 12 7 1 2.</_><_>11 13 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 3 5 -1.</_><_>5 13 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 4 6 -1.</_><_>4 13 2 3 2.</_><_>6 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 15 9 -1.</_><_>4 17 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 6 7 -1.</_><_>7 15 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 14 9 -1.</_><_>4 18 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 4 2 -1.</_><_>6 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 18 2 -1.</_><_>10 18 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 14 6 -1.</_><_>4 20 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 12 4 -1.</_><_>4 22 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 6 1 -1.</_><_>6 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 5 2 -1.</_><_>4 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 6 12 -1.</_><_>8 0 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 10 22 -1.</_><_>5 11 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 6 -1.</_><_>5 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 15 -1.</_><_>5 5 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 15 -1.</_><_>5 5 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 1 12 -1.</_><_>5 5 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 6 16 -1.</_><_>5 1 3 8 2.</_><_>8 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 8 12 -1.</_><_>5 1 4 6 2.</_><_>9 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 15 12 -1.</_><_>5 5 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 3 4 -1.</_><_>6 2 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 12 20 -1.</_><_>5 12 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 6 10 -1.</_><_>5 3 3 5 2.</_><_>8 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 8 15 -1.</_><_>9 3 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 13 16 -1.</_><_>5 11 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 15 10 -1.</_><_>5 8 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 16 20 -1.</_><_>5 14 16 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 2 2 -1.</_><_>5 5 1 1 2.</_><_>6 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 2 6 -1.</_><_>5 7 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 15 7 -1.</_><_>10 5 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 14 18 -1.</_><_>5 14 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 17 3 -1.</_><_>5 6 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 10 4 -1.</_><_>5 8 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 13 3 -1.</_><_>5 7 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 14 18 -1.</_><_>5 15 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 7 18 6 -1.</_><_>5 7 9 3 2.</_><_>14 10 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 2 3 -1.</_><_>5 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 4 6 -1.</_><_>5 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 14 12 -1.</_><_>5 14 14 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 2 2 -1.</_><_>5 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 16 10 -1.</_><_>5 14 16 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 3 1 -1.</_><_>6 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 3 12 -1.</_><_>6 10 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 3 6 -1.</_><_>5 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 14 4 -1.</_><_>5 10 7 2 2.</_><_>12 12 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 4 1 -1.</_><_>7 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 6 4 -1.</_><_>5 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 9 3 -1.</_><_>5 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 2 2 -1.</_><_>5 12 1 1 2.</_><_>6 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 4 4 -1.</_><_>5 12 2 2 2.</_><_>7 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 15 12 -1.</_><_>10 12 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 7 4 -1.</_><_>5 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 14 4 -1.</_><_>5 12 7 2 2.</_><_>12 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 11 9 -1.</_><_>5 15 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 14 4 -1.</_><_>5 14 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 14 8 -1.</_><_>5 13 7 4 2.</_><_>12 17 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 8 4 -1.</_><_>5 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 17 10 -1.</_><_>5 18 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 14 4 -1.</_><_>5 14 7 2 2.</_><_>12 16 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 9 2 -1.</_><_>5 15 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 2 3 -1.</_><_>5 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 6 2 -1.</_><_>7 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 8 2 -1.</_><_>5 15 4 1 2.</_><_>9 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 14 4 -1.</_><_>5 15 7 2 2.</_><_>12 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 10 6 -1.</_><_>5 17 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 13 4 -1.</_><_>5 17 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 15 3 -1.</_><_>5 16 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 19 6 -1.</_><_>5 17 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 6 2 -1.</_><_>7 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 6 3 -1.</_><_>7 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 13 6 -1.</_><_>5 20 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 14 4 -1.</_><_>5 20 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 17 6 -1.</_><_>5 20 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 6 2 -1.</_><_>7 19 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 19 4 -1.</_><_>5 21 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 4 3 -1.</_><_>5 21 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 12 2 -1.</_><_>5 21 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 21 12 2 -1.</_><_>5 21 6 1 2.</_><_>11 22 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 10 2 -1.</_><_>5 23 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 2 2 -1.</_><_>6 0 1 1 2.</_><_>7 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 8 -1.</_><_>10 0 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 6 -1.</_><_>6 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 10 -1.</_><_>6 5 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 13 6 -1.</_><_>6 2 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 12 18 -1.</_><_>6 10 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 13 12 -1.</_><_>6 5 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 12 12 -1.</_><_>6 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 12 12 -1.</_><_>6 7 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 12 12 -1.</_><_>6 9 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 14 6 -1.</_><_>6 6 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 12 3 -1.</_><_>10 5 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 18 7 -1.</_><_>12 5 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 10 4 -1.</_><_>6 7 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 6 14 -1.</_><_>9 6 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 12 7 -1.</_><_>10 6 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 15 3 -1.</_><_>11 6 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 7 6 -1.</_><_>6 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 2 3 -1.</_><_>6 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 3 4 -1.</_><_>6 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 8 6 -1.</_><_>6 9 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 12 16 -1.</_><_>6 15 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 16 16 -1.</_><_>6 15 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 2 4 -1.</_><_>6 8 1 2 2.</_><_>7 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 2 6 -1.</_><_>6 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 3 4 -1.</_><_>6 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 6 6 -1.</_><_>6 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 14 2 -1.</_><_>6 8 7 1 2.</_><_>13 9 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 7 6 -1.</_><_>6 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 10 4 -1.</_><_>6 10 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 4 4 -1.</_><_>6 9 2 2 2.</_><_>8 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 4 6 -1.</_><_>6 9 2 3 2.</_><_>8 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 7 9 -1.</_><_>6 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 11 6 -1.</_><_>6 11 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 18 8 -1.</_><_>6 10 9 4 2.</_><_>15 14 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 2 2 -1.</_><_>6 11 1 1 2.</_><_>7 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 4 4 -1.</_><_>6 11 2 2 2.</_><_>8 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 2 6 -1.</_><_>6 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 1 12 -1.</_><_>6 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 3 4 -1.</_><_>6 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 10 6 -1.</_><_>6 12 5 3 2.</_><_>11 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 8 4 -1.</_><_>10 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 7 4 -1.</_><_>6 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 14 4 -1.</_><_>6 15 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 12 6 -1.</_><_>6 17 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 13 4 -1.</_><_>6 16 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 12 4 -1.</_><_>6 15 6 2 2.</_><_>12 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 13 9 -1.</_><_>6 18 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 2 2 -1.</_><_>6 16 1 1 2.</_><_>7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 6 1 -1.</_><_>8 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 17 4 6 -1.</_><_>6 20 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 9 4 -1.</_><_>6 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 10 6 -1.</_><_>6 20 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 12 2 -1.</_><_>6 19 6 1 2.</_><_>12 20 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 2 2 -1.</_><_>6 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 5 2 -1.</_><_>6 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 15 2 -1.</_><_>6 23 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 1 9 -1.</_><_>7 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 6 5 -1.</_><_>9 0 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 6 5 -1.</_><_>10 0 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 12 13 -1.</_><_>11 0 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 9 -1.</_><_>7 3 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 4 1 -1.</_><_>9 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 9 -1.</_><_>7 4 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 11 9 -1.</_><_>7 4 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 11 8 -1.</_><_>7 5 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 6 1 -1.</_><_>9 2 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 15 18 -1.</_><_>7 11 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 3 9 1 -1.</_><_>10 3 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 4 6 -1.</_><_>7 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 12 8 -1.</_><_>7 4 6 4 2.</_><_>13 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 2 2 -1.</_><_>7 6 1 1 2.</_><_>8 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 7 15 -1.</_><_>7 11 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 12 8 -1.</_><_>7 10 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 3 9 -1.</_><_>7 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 8 6 -1.</_><_>7 10 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 2 6 -1.</_><_>7 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 1 9 -1.</_><_>7 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 3 9 -1.</_><_>8 9 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 4 12 -1.</_><_>7 9 2 6 2.</_><_>9 15 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 10 4 -1.</_><_>7 9 5 2 2.</_><_>12 11 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 2 6 -1.</_><_>7 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 3 6 -1.</_><_>7 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 4 6 -1.</_><_>7 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 5 4 -1.</_><_>7 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 5 6 -1.</_><_>7 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 16 6 -1.</_><_>7 10 8 3 2.</_><_>15 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 9 12 -1.</_><_>7 14 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 2 4 -1.</_><_>7 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 4 4 -1.</_><_>7 11 2 2 2.</_><_>9 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 3 4 -1.</_><_>7 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 8 4 -1.</_><_>7 11 4 2 2.</_><_>11 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 10 3 -1.</_><_>7 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 6 4 -1.</_><_>7 12 3 2 2.</_><_>10 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 10 4 -1.</_><_>7 12 5 2 2.</_><_>12 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 10 6 -1.</_><_>7 14 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 6 9 -1.</_><_>10 13 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 13 9 -1.</_><_>7 16 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 6 2 -1.</_><_>7 14 3 1 2.</_><_>10 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 6 4 -1.</_><_>7 14 3 2 2.</_><_>10 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 8 4 -1.</_><_>7 14 4 2 2.</_><_>11 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 5 2 -1.</_><_>7 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 10 4 -1.</_><_>7 14 5 2 2.</_><_>12 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 15 10 -1.</_><_>12 14 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 8 8 -1.</_><_>7 19 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 11 9 -1.</_><_>7 18 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 2 1 -1.</_><_>8 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 2 2 -1.</_><_>7 16 1 1 2.</_><_>8 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 15 8 -1.</_><_>12 16 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 16 15 8 -1.</_><_>7 20 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 11 6 -1.</_><_>7 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 16 6 -1.</_><_>7 19 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 8 2 -1.</_><_>7 18 4 1 2.</_><_>11 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 4 6 -1.</_><_>7 21 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 11 6 -1.</_><_>7 20 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 16 6 -1.</_><_>7 21 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 19 2 3 -1.</_><_>7 20 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 6 1 -1.</_><_>9 20 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 2 2 -1.</_><_>7 21 1 1 2.</_><_>8 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 1 2 -1.</_><_>7 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 2 2 -1.</_><_>7 22 1 1 2.</_><_>8 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 6 1 -1.</_><_>9 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 2 3 -1.</_><_>8 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 4 3 -1.</_><_>10 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 7 9 -1.</_><_>8 3 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 8 9 -1.</_><_>8 3 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 8 10 -1.</_><_>8 5 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 8 18 -1.</_><_>8 9 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 12 -1.</_><_>8 4 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 10 6 -1.</_><_>8 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 15 14 -1.</_><_>8 7 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 6 2 -1.</_><_>10 1 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 10 12 -1.</_><_>8 1 5 6 2.</_><_>13 7 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 10 2 -1.</_><_>8 2 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 10 20 -1.</_><_>8 11 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 12 3 -1.</_><_>8 2 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 2 2 -1.</_><_>8 2 1 1 2.</_><_>9 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 8 8 -1.</_><_>8 6 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 10 20 -1.</_><_>8 12 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 14 19 -1.</_><_>15 3 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 4 2 -1.</_><_>8 4 2 1 2.</_><_>10 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 6 2 -1.</_><_>8 4 3 1 2.</_><_>11 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 2 3 -1.</_><_>8 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 7 18 -1.</_><_>8 14 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 8 6 -1.</_><_>8 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 2 9 -1.</_><_>8 9 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 4 12 -1.</_><_>8 6 2 6 2.</_><_>10 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 8 2 -1.</_><_>8 6 4 1 2.</_><_>12 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 1 4 -1.</_><_>8 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 2 9 -1.</_><_>8 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 5 3 -1.</_><_>8 8 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 2 9 -1.</_><_>8 11 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 3 4 -1.</_><_>8 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 4 6 -1.</_><_>8 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 8 4 -1.</_><_>8 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 10 -1.</_><_>9 9 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 2 6 -1.</_><_>8 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 2 -1.</_><_>8 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 6 6 -1.</_><_>8 9 3 3 2.</_><_>11 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 5 15 -1.</_><_>8 14 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 10 10 -1.</_><_>8 9 5 5 2.</_><_>13 14 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 16 8 -1.</_><_>8 9 8 4 2.</_><_>16 13 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 9 3 -1.</_><_>8 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 2 1 -1.</_><_>9 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 2 4 -1.</_><_>8 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 2 6 -1.</_><_>8 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 4 -1.</_><_>8 10 2 2 2.</_><_>10 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 6 -1.</_><_>8 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 6 6 -1.</_><_>8 12 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 1 4 -1.</_><_>8 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 2 6 -1.</_><_>8 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 4 -1.</_><_>8 11 2 2 2.</_><_>10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 6 -1.</_><_>8 11 2 3 2.</_><_>10 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 6 4 -1.</_><_>8 11 3 2 2.</_><_>11 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 10 4 -1.</_><_>8 11 5 2 2.</_><_>13 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 6 12 -1.</_><_>8 15 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 16 2 -1.</_><_>16 11 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 8 6 -1.</_><_>8 13 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 2 2 -1.</_><_>8 12 1 1 2.</_><_>9 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 8 4 -1.</_><_>8 12 4 2 2.</_><_>12 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 2 -1.</_><_>8 12 5 1 2.</_><_>13 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 4 -1.</_><_>8 12 5 2 2.</_><_>13 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 6 -1.</_><_>8 12 5 3 2.</_><_>13 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 15 9 -1.</_><_>13 12 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 6 12 -1.</_><_>8 16 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 6 6 -1.</_><_>8 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 10 4 -1.</_><_>8 16 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 9 9 -1.</_><_>8 18 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 10 9 -1.</_><_>8 18 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 11 4 -1.</_><_>8 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 4 4 -1.</_><_>8 16 2 2 2.</_><_>10 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 17 8 2 -1.</_><_>8 17 4 1 2.</_><_>12 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 8 6 -1.</_><_>8 18 4 3 2.</_><_>12 21 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 9 6 -1.</_><_>8 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 19 10 4 -1.</_><_>8 21 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 14 4 -1.</_><_>8 22 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 2 2 -1.</_><_>8 21 1 1 2.</_><_>9 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 2 2 -1.</_><_>8 22 1 1 2.</_><_>9 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 7 2 -1.</_><_>8 23 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 2 2 -1.</_><_>9 0 1 1 2.</_><_>10 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 6 -1.</_><_>9 0 2 3 2.</_><_>11 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 12 9 -1.</_><_>13 0 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 10 7 -1.</_><_>14 0 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 21 -1.</_><_>14 0 5 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 12 1 -1.</_><_>15 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 7 12 -1.</_><_>9 4 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 9 6 -1.</_><_>9 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 13 2 -1.</_><_>9 1 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 4 22 -1.</_><_>11 1 2 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 10 3 -1.</_><_>9 2 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 9 9 -1.</_><_>9 5 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 14 12 -1.</_><_>9 6 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 4 2 -1.</_><_>9 3 2 1 2.</_><_>11 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 4 20 -1.</_><_>11 3 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 14 4 -1.</_><_>9 3 7 2 2.</_><_>16 5 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 14 19 -1.</_><_>16 3 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 14 20 -1.</_><_>16 3 7 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 9 20 -1.</_><_>9 13 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 2 3 -1.</_><_>9 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 4 20 -1.</_><_>9 4 2 10 2.</_><_>11 14 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 4 3 -1.</_><_>9 5 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 4 4 -1.</_><_>9 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 9 3 -1.</_><_>9 5 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 2 2 -1.</_><_>9 5 1 1 2.</_><_>10 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 4 4 -1.</_><_>9 6 2 2 2.</_><_>11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 3 4 -1.</_><_>9 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 10 18 -1.</_><_>14 6 5 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 14 6 -1.</_><_>9 8 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 1 2 -1.</_><_>9 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 3 1 -1.</_><_>10 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 1 4 -1.</_><_>9 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 4 -1.</_><_>9 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 6 -1.</_><_>9 9 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 4 4 -1.</_><_>9 7 2 2 2.</_><_>11 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 4 6 -1.</_><_>9 7 2 3 2.</_><_>11 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 3 9 -1.</_><_>9 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 1 2 -1.</_><_>9 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 2 -1.</_><_>9 8 1 1 2.</_><_>10 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 4 2 -1.</_><_>9 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 9 6 -1.</_><_>9 10 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 1 4 -1.</_><_>9 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 2 -1.</_><_>9 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 6 -1.</_><_>9 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 4 -1.</_><_>9 9 3 2 2.</_><_>12 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 10 -1.</_><_>9 9 3 5 2.</_><_>12 14 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 6 -1.</_><_>9 11 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 2 2 -1.</_><_>9 10 1 1 2.</_><_>10 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 1 4 -1.</_><_>9 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 6 6 -1.</_><_>9 10 3 3 2.</_><_>12 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 6 10 -1.</_><_>9 10 3 5 2.</_><_>12 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 6 14 -1.</_><_>9 10 3 7 2.</_><_>12 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 4 4 -1.</_><_>9 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 4 6 -1.</_><_>9 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 5 12 -1.</_><_>9 14 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 14 12 -1.</_><_>9 10 7 6 2.</_><_>16 16 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 2 2 -1.</_><_>9 11 1 1 2.</_><_>10 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 8 4 -1.</_><_>9 11 4 2 2.</_><_>13 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 12 8 -1.</_><_>13 11 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 2 2 -1.</_><_>9 12 1 1 2.</_><_>10 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 6 6 -1.</_><_>11 12 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 3 4 -1.</_><_>9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 3 6 -1.</_><_>9 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 2 2 -1.</_><_>9 13 1 1 2.</_><_>10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 2 6 -1.</_><_>9 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 4 6 -1.</_><_>9 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 12 10 -1.</_><_>13 13 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 15 10 -1.</_><_>14 13 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 7 4 -1.</_><_>9 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 2 2 -1.</_><_>9 14 1 1 2.</_><_>10 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 6 4 -1.</_><_>9 14 3 2 2.</_><_>12 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 8 2 -1.</_><_>9 15 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 3 1 -1.</_><_>10 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 2 2 -1.</_><_>9 15 1 1 2.</_><_>10 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 15 5 -1.</_><_>14 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 6 6 -1.</_><_>9 17 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 15 1 -1.</_><_>14 16 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 8 8 -1.</_><_>9 20 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 3 3 -1.</_><_>9 18 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 8 4 -1.</_><_>9 19 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 8 2 -1.</_><_>9 18 4 1 2.</_><_>13 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 19 7 4 -1.</_><_>9 21 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 3 1 -1.</_><_>10 20 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 4 3 -1.</_><_>11 20 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 2 2 -1.</_><_>9 21 1 1 2.</_><_>10 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 22 9 2 -1.</_><_>9 23 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 3 11 -1.</_><_>11 0 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 2 -1.</_><_>10 0 2 1 2.</_><_>12 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 4 -1.</_><_>10 0 2 2 2.</_><_>12 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 8 -1.</_><_>10 0 2 4 2.</_><_>12 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 10 16 -1.</_><_>10 0 5 8 2.</_><_>15 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 14 8 -1.</_><_>10 4 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 1 3 -1.</_><_>10 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 4 4 -1.</_><_>10 1 2 2 2.</_><_>12 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 6 5 -1.</_><_>13 1 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 9 12 -1.</_><_>13 1 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 14 -1.</_><_>14 1 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 5 12 -1.</_><_>10 5 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 14 4 -1.</_><_>10 1 7 2 2.</_><_>17 3 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 3 20 -1.</_><_>10 12 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 10 8 -1.</_><_>10 2 5 4 2.</_><_>15 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 6 -1.</_><_>10 2 6 3 2.</_><_>16 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 8 -1.</_><_>10 2 6 4 2.</_><_>16 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 20 -1.</_><_>16 2 6 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 3 14 6 -1.</_><_>10 5 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 4 13 -1.</_><_>12 5 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 4 2 -1.</_><_>10 6 2 1 2.</_><_>12 7 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 2 4 -1.</_><_>10 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 4 2 -1.</_><_>10 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 4 4 -1.</_><_>10 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 2 2 -1.</_><_>10 7 1 1 2.</_><_>11 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 4 4 -1.</_><_>10 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 4 6 -1.</_><_>10 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 5 6 -1.</_><_>10 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 10 6 -1.</_><_>10 9 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 1 4 -1.</_><_>10 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 1 6 -1.</_><_>10 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 2 6 -1.</_><_>10 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 3 4 -1.</_><_>10 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 3 6 -1.</_><_>10 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 5 2 -1.</_><_>10 9 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 6 2 -1.</_><_>10 9 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 14 4 -1.</_><_>10 8 7 2 2.</_><_>17 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 2 -1.</_><_>10 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 6 -1.</_><_>10 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 3 12 -1.</_><_>10 13 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 2 -1.</_><_>10 10 1 1 2.</_><_>11 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 4 -1.</_><_>10 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 6 2 -1.</_><_>12 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 6 -1.</_><_>10 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 9 -1.</_><_>10 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 4 -1.</_><_>10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 4 6 -1.</_><_>10 11 2 3 2.</_><_>12 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 9 -1.</_><_>10 14 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 6 3 -1.</_><_>10 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 3 10 -1.</_><_>11 12 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 8 4 -1.</_><_>10 12 4 2 2.</_><_>14 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 11 4 -1.</_><_>10 14 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 2 6 -1.</_><_>10 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 4 8 -1.</_><_>10 13 2 4 2.</_><_>12 17 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 4 4 -1.</_><_>10 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 12 6 -1.</_><_>14 13 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 2 6 -1.</_><_>10 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 2 9 -1.</_><_>10 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 6 -1.</_><_>10 14 2 3 2.</_><_>12 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 3 4 -1.</_><_>10 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 3 1 -1.</_><_>11 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 2 2 -1.</_><_>10 15 1 1 2.</_><_>11 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 5 3 -1.</_><_>10 16 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 12 8 -1.</_><_>10 15 6 4 2.</_><_>16 19 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 14 2 -1.</_><_>17 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 3 1 -1.</_><_>11 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 2 2 -1.</_><_>10 16 1 1 2.</_><_>11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 10 2 -1.</_><_>15 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 6 3 -1.</_><_>10 17 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 8 6 -1.</_><_>10 19 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 12 3 -1.</_><_>14 17 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 4 -1.</_><_>10 18 2 2 2.</_><_>12 20 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 9 6 -1.</_><_>10 20 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 3 1 -1.</_><_>11 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 2 3 -1.</_><_>10 20 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 3 2 -1.</_><_>10 20 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 3 4 -1.</_><_>10 21 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 19 6 4 -1.</_><_>10 21 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 2 2 -1.</_><_>10 20 1 1 2.</_><_>11 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 4 4 -1.</_><_>10 20 2 2 2.</_><_>12 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 3 3 -1.</_><_>10 21 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 3 4 -1.</_><_>10 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 6 1 -1.</_><_>12 21 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 7 3 -1.</_><_>10 22 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 22 3 2 -1.</_><_>10 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 23 12 1 -1.</_><_>14 23 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 4 4 -1.</_><_>11 0 2 2 2.</_><_>13 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 11 24 -1.</_><_>11 8 11 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 6 22 -1.</_><_>11 1 3 11 2.</_><_>14 12 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 10 8 -1.</_><_>11 2 5 4 2.</_><_>16 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 2 2 -1.</_><_>11 3 1 1 2.</_><_>12 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 3 4 -1.</_><_>12 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 12 3 -1.</_><_>15 4 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 11 3 -1.</_><_>11 5 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 2 4 -1.</_><_>11 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 3 4 -1.</_><_>11 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 10 3 -1.</_><_>11 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 3 1 -1.</_><_>12 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 4 -1.</_><_>11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 5 2 -1.</_><_>11 7 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 12 6 -1.</_><_>11 6 6 3 2.</_><_>17 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 2 2 -1.</_><_>11 7 1 1 2.</_><_>12 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 4 -1.</_><_>11 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 3 2 -1.</_><_>11 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 5 9 -1.</_><_>11 10 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 2 -1.</_><_>11 8 1 1 2.</_><_>12 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 1 4 -1.</_><_>11 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 2 -1.</_><_>11 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 6 -1.</_><_>11 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 10 4 -1.</_><_>16 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 1 4 -1.</_><_>11 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 4 -1.</_><_>11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 6 -1.</_><_>11 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 6 -1.</_><_>11 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 10 -1.</_><_>11 9 2 5 2.</_><_>13 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 6 -1.</_><_>11 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 9 -1.</_><_>11 12 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 4 -1.</_><_>11 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 6 9 -1.</_><_>11 12 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 1 -1.</_><_>12 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 2 -1.</_><_>11 10 1 1 2.</_><_>12 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 6 -1.</_><_>11 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 12 -1.</_><_>11 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 4 6 -1.</_><_>11 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 5 6 -1.</_><_>11 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 12 14 -1.</_><_>11 17 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 2 -1.</_><_>11 11 1 1 2.</_><_>12 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 4 -1.</_><_>11 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 6 -1.</_><_>11 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 4 4 -1.</_><_>11 11 2 2 2.</_><_>13 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 4 4 -1.</_><_>11 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 10 10 -1.</_><_>11 11 5 5 2.</_><_>16 16 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 7 2 -1.</_><_>11 12 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 4 -1.</_><_>11 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 4 4 -1.</_><_>11 12 2 2 2.</_><_>13 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 3 4 -1.</_><_>11 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 3 6 -1.</_><_>11 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 4 2 -1.</_><_>11 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 8 4 -1.</_><_>11 12 4 2 2.</_><_>15 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 12 8 -1.</_><_>11 12 6 4 2.</_><_>17 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 3 1 -1.</_><_>12 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 2 2 -1.</_><_>11 14 1 1 2.</_><_>12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 5 6 -1.</_><_>11 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 12 6 -1.</_><_>15 15 4 6 3.</_></rects>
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
      <rects><_>11 17 3 4 -1.</_><_>11 19 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 2 2 -1.</_><_>11 18 1 1 2.</_><_>12 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 1 3 -1.</_><_>11 20 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 21 1 2 -1.</_><_>11 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 21 6 1 -1.</_><_>13 21 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 3 1 -1.</_><_>12 23 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 1 12 -1.</_><_>12 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 1 18 -1.</_><_>12 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 9 15 -1.</_><_>15 0 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 1 -1.</_><_>16 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 10 1 -1.</_><_>17 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 5 6 -1.</_><_>12 2 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 11 3 -1.</_><_>12 1 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 4 14 -1.</_><_>12 1 2 7 2.</_><_>14 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 6 14 -1.</_><_>12 1 3 7 2.</_><_>15 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 23 -1.</_><_>16 1 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 10 4 -1.</_><_>12 1 5 2 2.</_><_>17 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 10 8 -1.</_><_>12 1 5 4 2.</_><_>17 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 14 -1.</_><_>12 1 6 7 2.</_><_>18 8 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 6 -1.</_><_>12 3 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 6 -1.</_><_>12 4 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 4 20 -1.</_><_>14 2 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 12 10 -1.</_><_>12 2 6 5 2.</_><_>18 7 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 3 8 6 -1.</_><_>12 3 4 3 2.</_><_>16 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 2 3 -1.</_><_>12 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 2 6 -1.</_><_>12 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 9 -1.</_><_>16 4 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 20 -1.</_><_>16 4 4 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 2 6 -1.</_><_>12 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 12 16 -1.</_><_>16 5 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 1 4 -1.</_><_>12 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 1 4 -1.</_><_>12 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 12 -1.</_><_>16 7 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 2 -1.</_><_>12 8 1 1 2.</_><_>13 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 1 4 -1.</_><_>12 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 1 15 -1.</_><_>12 13 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 6 -1.</_><_>12 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 3 6 -1.</_><_>12 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 4 6 -1.</_><_>12 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 6 9 -1.</_><_>12 11 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 12 3 -1.</_><_>12 9 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 2 -1.</_><_>12 9 1 1 2.</_><_>13 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 4 -1.</_><_>12 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 6 -1.</_><_>12 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 4 4 -1.</_><_>12 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 4 9 -1.</_><_>12 12 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 12 5 -1.</_><_>16 9 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 12 12 -1.</_><_>16 9 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 12 13 -1.</_><_>16 9 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 12 4 -1.</_><_>12 9 6 2 2.</_><_>18 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 2 -1.</_><_>12 10 1 1 2.</_><_>13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 1 6 -1.</_><_>12 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 1 9 -1.</_><_>12 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 4 -1.</_><_>12 10 2 2 2.</_><_>14 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 3 6 -1.</_><_>12 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 4 -1.</_><_>12 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 11 6 -1.</_><_>12 13 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 4 6 -1.</_><_>14 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 2 2 -1.</_><_>12 12 1 1 2.</_><_>13 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 4 4 -1.</_><_>12 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 4 6 -1.</_><_>12 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 4 9 -1.</_><_>12 15 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 2 6 -1.</_><_>12 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 2 9 -1.</_><_>12 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 3 6 -1.</_><_>12 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 12 2 -1.</_><_>16 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 10 10 -1.</_><_>12 14 5 5 2.</_><_>17 19 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 1 4 -1.</_><_>12 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 10 4 -1.</_><_>17 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 6 1 -1.</_><_>14 18 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 6 2 -1.</_><_>14 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 2 6 -1.</_><_>12 20 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 9 6 -1.</_><_>12 20 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 19 2 2 -1.</_><_>12 19 1 1 2.</_><_>13 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 1 2 -1.</_><_>12 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 2 2 -1.</_><_>12 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 2 2 -1.</_><_>13 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 3 15 -1.</_><_>13 5 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 8 6 -1.</_><_>13 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 4 10 -1.</_><_>13 1 2 5 2.</_><_>15 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 3 22 -1.</_><_>13 12 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 2 2 -1.</_><_>13 2 1 1 2.</_><_>14 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 2 12 -1.</_><_>13 2 1 6 2.</_><_>14 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 3 3 -1.</_><_>13 3 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 10 6 -1.</_><_>13 2 5 3 2.</_><_>18 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 9 12 -1.</_><_>13 6 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 8 20 -1.</_><_>13 3 4 10 2.</_><_>17 13 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 11 6 -1.</_><_>13 5 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 4 4 18 -1.</_><_>13 13 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 2 8 -1.</_><_>13 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 3 12 -1.</_><_>13 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 1 4 -1.</_><_>13 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 2 9 -1.</_><_>13 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 3 6 -1.</_><_>13 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 10 14 -1.</_><_>13 7 5 7 2.</_><_>18 14 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 2 1 -1.</_><_>14 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 3 4 -1.</_><_>13 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 3 6 -1.</_><_>13 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 1 4 -1.</_><_>13 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 1 6 -1.</_><_>13 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 3 -1.</_><_>13 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 4 -1.</_><_>13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 3 6 -1.</_><_>13 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 1 6 -1.</_><_>13 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 6 14 -1.</_><_>15 10 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 3 6 -1.</_><_>13 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 2 2 -1.</_><_>13 11 1 1 2.</_><_>14 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 3 4 -1.</_><_>13 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 4 6 -1.</_><_>13 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 6 6 -1.</_><_>13 14 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 2 -1.</_><_>13 12 1 1 2.</_><_>14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 1 9 -1.</_><_>13 15 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 2 2 -1.</_><_>13 13 1 1 2.</_><_>14 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 6 1 -1.</_><_>15 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 8 8 -1.</_><_>13 13 4 4 2.</_><_>17 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 2 2 -1.</_><_>13 14 1 1 2.</_><_>14 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 3 1 -1.</_><_>14 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 2 2 -1.</_><_>13 15 1 1 2.</_><_>14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 6 3 -1.</_><_>15 18 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 5 3 -1.</_><_>13 19 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 21 11 3 -1.</_><_>13 22 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 22 2 2 -1.</_><_>13 22 1 1 2.</_><_>14 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 23 -1.</_><_>16 0 2 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 5 18 -1.</_><_>14 6 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 14 -1.</_><_>14 0 5 7 2.</_><_>19 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 6 8 -1.</_><_>16 1 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 8 6 -1.</_><_>14 2 4 3 2.</_><_>18 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 8 8 -1.</_><_>14 3 4 4 2.</_><_>18 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 7 9 -1.</_><_>14 6 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 10 12 -1.</_><_>14 7 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 3 3 -1.</_><_>14 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 9 8 -1.</_><_>17 4 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 8 10 -1.</_><_>14 4 4 5 2.</_><_>18 9 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 10 9 -1.</_><_>14 7 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 9 4 -1.</_><_>17 5 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 6 2 -1.</_><_>14 6 3 1 2.</_><_>17 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 2 6 -1.</_><_>14 9 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 8 17 -1.</_><_>18 7 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 1 9 -1.</_><_>14 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 4 2 -1.</_><_>14 8 2 1 2.</_><_>16 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 2 4 -1.</_><_>14 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 7 3 -1.</_><_>14 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 1 4 -1.</_><_>14 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 10 8 -1.</_><_>14 13 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 3 6 -1.</_><_>14 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 10 10 -1.</_><_>19 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 2 -1.</_><_>14 11 1 1 2.</_><_>15 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 6 -1.</_><_>14 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 3 6 -1.</_><_>14 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 6 10 -1.</_><_>14 11 3 5 2.</_><_>17 16 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 4 6 -1.</_><_>14 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 1 6 -1.</_><_>14 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 9 1 -1.</_><_>17 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 3 4 -1.</_><_>14 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 3 6 -1.</_><_>14 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 8 8 -1.</_><_>14 13 4 4 2.</_><_>18 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 10 3 -1.</_><_>19 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 3 3 -1.</_><_>14 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 2 2 -1.</_><_>14 16 1 1 2.</_><_>15 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 6 1 -1.</_><_>16 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 18 2 5 -1.</_><_>15 18 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 18 9 4 -1.</_><_>17 18 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 21 8 3 -1.</_><_>14 22 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 10 2 -1.</_><_>19 22 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 23 10 1 -1.</_><_>19 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 2 14 -1.</_><_>16 0 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 14 -1.</_><_>18 0 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 8 8 -1.</_><_>15 0 4 4 2.</_><_>19 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 4 18 -1.</_><_>15 6 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 6 6 -1.</_><_>15 2 3 3 2.</_><_>18 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 8 8 -1.</_><_>15 2 4 4 2.</_><_>19 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 3 8 -1.</_><_>16 3 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 9 13 -1.</_><_>18 3 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 7 3 -1.</_><_>15 4 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 10 -1.</_><_>18 4 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 11 -1.</_><_>18 4 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 3 3 -1.</_><_>15 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 3 3 -1.</_><_>15 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 4 4 -1.</_><_>15 7 2 2 2.</_><_>17 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 2 6 -1.</_><_>15 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 3 10 -1.</_><_>15 13 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 9 7 -1.</_><_>18 8 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 9 12 -1.</_><_>18 8 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 9 16 -1.</_><_>18 8 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 2 2 -1.</_><_>15 9 1 1 2.</_><_>16 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 6 14 -1.</_><_>17 10 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 9 13 -1.</_><_>18 10 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 4 9 -1.</_><_>15 13 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 1 4 -1.</_><_>15 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 8 5 -1.</_><_>19 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 2 2 -1.</_><_>15 12 1 1 2.</_><_>16 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 5 -1.</_><_>18 13 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 8 6 -1.</_><_>15 13 4 3 2.</_><_>19 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 7 3 -1.</_><_>15 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 6 2 -1.</_><_>17 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 9 5 -1.</_><_>18 14 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 9 8 -1.</_><_>18 14 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 2 2 -1.</_><_>15 15 1 1 2.</_><_>16 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 16 9 5 -1.</_><_>18 16 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 16 8 3 -1.</_><_>15 17 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 17 8 6 -1.</_><_>15 17 4 3 2.</_><_>19 20 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 19 2 2 -1.</_><_>15 19 1 1 2.</_><_>16 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 2 2 -1.</_><_>15 22 1 1 2.</_><_>16 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 9 2 -1.</_><_>18 22 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 4 1 -1.</_><_>18 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 6 8 -1.</_><_>16 0 3 4 2.</_><_>19 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 8 1 -1.</_><_>20 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 4 22 -1.</_><_>16 1 2 11 2.</_><_>18 12 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 6 12 -1.</_><_>16 1 3 6 2.</_><_>19 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 8 2 -1.</_><_>16 1 4 1 2.</_><_>20 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 8 3 -1.</_><_>16 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 2 4 -1.</_><_>16 2 1 2 2.</_><_>17 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 6 10 -1.</_><_>16 2 3 5 2.</_><_>19 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 6 12 -1.</_><_>19 2 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 5 8 15 -1.</_><_>20 5 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 5 8 4 -1.</_><_>16 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 5 8 12 -1.</_><_>16 9 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 1 6 -1.</_><_>16 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 3 6 -1.</_><_>17 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 4 4 -1.</_><_>16 9 2 2 2.</_><_>18 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 8 8 -1.</_><_>20 9 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 1 6 -1.</_><_>16 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 3 3 -1.</_><_>17 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 6 9 -1.</_><_>18 10 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 8 11 -1.</_><_>20 10 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 2 2 -1.</_><_>16 11 1 1 2.</_><_>17 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 8 11 -1.</_><_>20 11 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 3 3 -1.</_><_>17 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 16 8 1 -1.</_><_>20 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 19 2 2 -1.</_><_>16 19 1 1 2.</_><_>17 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 2 2 -1.</_><_>16 21 1 1 2.</_><_>17 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 8 3 -1.</_><_>20 21 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 2 2 -1.</_><_>16 22 1 1 2.</_><_>17 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 5 2 -1.</_><_>16 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 2 1 -1.</_><_>18 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 3 4 -1.</_><_>17 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 6 3 -1.</_><_>20 1 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 6 6 -1.</_><_>17 2 3 3 2.</_><_>20 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 6 3 -1.</_><_>17 3 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 2 2 -1.</_><_>17 4 1 1 2.</_><_>18 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 3 3 -1.</_><_>17 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 6 8 -1.</_><_>17 4 3 4 2.</_><_>20 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 7 12 -1.</_><_>17 8 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 5 7 15 -1.</_><_>17 10 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 2 6 -1.</_><_>17 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 8 6 9 -1.</_><_>19 8 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 2 2 -1.</_><_>17 9 1 1 2.</_><_>18 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 2 4 -1.</_><_>17 9 1 2 2.</_><_>18 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 3 14 -1.</_><_>18 9 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 3 3 -1.</_><_>18 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 7 4 -1.</_><_>17 12 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 2 6 -1.</_><_>17 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 13 2 2 -1.</_><_>17 13 1 1 2.</_><_>18 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 14 2 2 -1.</_><_>18 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 14 6 5 -1.</_><_>19 14 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 15 7 9 -1.</_><_>17 18 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 16 2 2 -1.</_><_>17 16 1 1 2.</_><_>18 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 16 3 3 -1.</_><_>17 17 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 19 2 2 -1.</_><_>17 19 1 1 2.</_><_>18 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 20 2 2 -1.</_><_>17 20 1 1 2.</_><_>18 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 21 6 2 -1.</_><_>19 21 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 4 1 -1.</_><_>20 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 1 -1.</_><_>21 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 2 -1.</_><_>21 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 10 -1.</_><_>18 0 3 5 2.</_><_>21 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 6 6 -1.</_><_>18 4 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 4 -1.</_><_>20 3 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 2 2 -1.</_><_>18 4 1 1 2.</_><_>19 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 4 8 -1.</_><_>18 4 2 4 2.</_><_>20 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 6 11 -1.</_><_>20 5 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 6 9 -1.</_><_>20 6 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 6 12 -1.</_><_>21 6 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 6 6 -1.</_><_>20 7 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 6 11 -1.</_><_>21 7 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 3 10 -1.</_><_>19 8 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 6 -1.</_><_>18 11 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 3 4 -1.</_><_>18 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 2 4 -1.</_><_>18 11 1 2 2.</_><_>19 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 2 4 -1.</_><_>18 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 11 6 8 -1.</_><_>18 11 3 4 2.</_><_>21 15 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 2 2 -1.</_><_>18 12 1 1 2.</_><_>19 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 1 2 -1.</_><_>18 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 6 1 -1.</_><_>21 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 4 2 -1.</_><_>18 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 2 2 -1.</_><_>19 0 1 1 2.</_><_>20 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 2 -1.</_><_>21 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 5 4 -1.</_><_>19 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 3 1 -1.</_><_>20 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 2 2 -1.</_><_>19 5 1 1 2.</_><_>20 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 4 6 -1.</_><_>19 8 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 6 4 10 -1.</_><_>21 6 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 12 3 1 -1.</_><_>20 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 21 4 3 -1.</_><_>21 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 21 3 2 -1.</_><_>19 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 22 3 1 -1.</_><_>20 22 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 22 4 2 -1.</_><_>21 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 2 2 -1.</_><_>20 0 1 1 2.</_><_>21 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 2 -1.</_><_>20 0 2 1 2.</_><_>22 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 8 -1.</_><_>20 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 2 2 -1.</_><_>20 1 1 1 2.</_><_>21 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 4 22 -1.</_><_>22 1 2 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 4 21 -1.</_><_>20 9 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 2 -1.</_><_>22 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 2 2 -1.</_><_>20 4 1 1 2.</_><_>21 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 2 10 -1.</_><_>20 4 1 5 2.</_><_>21 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 2 -1.</_><_>22 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 6 -1.</_><_>20 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 5 4 6 -1.</_><_>22 5 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 5 4 3 -1.</_><_>20 6 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 3 2 -1.</_><_>21 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 8 2 1 -1.</_><_>21 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 8 2 2 -1.</_><_>20 8 1 1 2.</_><_>21 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 8 2 16 -1.</_><_>20 16 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 2 4 -1.</_><_>20 9 1 2 2.</_><_>21 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 3 5 -1.</_><_>21 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 4 8 -1.</_><_>20 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 11 3 1 -1.</_><_>21 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 14 3 1 -1.</_><_>21 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 18 2 2 -1.</_><_>20 18 1 1 2.</_><_>21 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 4 2 -1.</_><_>22 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 2 1 -1.</_><_>21 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 3 1 -1.</_><_>21 20 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 21 4 1 -1.</_><_>22 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 21 4 3 -1.</_><_>22 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 1 2 -1.</_><_>20 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 3 1 -1.</_><_>21 22 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 4 2 -1.</_><_>22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 23 4 1 -1.</_><_>22 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 2 2 -1.</_><_>21 0 1 1 2.</_><_>22 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 1 1 15 -1.</_><_>21 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 3 14 -1.</_><_>21 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 3 2 2 -1.</_><_>21 3 1 1 2.</_><_>22 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 3 3 -1.</_><_>22 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 3 4 -1.</_><_>21 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 7 3 6 -1.</_><_>22 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 11 3 1 -1.</_><_>22 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 11 1 6 -1.</_><_>21 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 12 3 11 -1.</_><_>22 12 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 13 3 3 -1.</_><_>22 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 20 2 2 -1.</_><_>21 20 1 1 2.</_><_>22 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 1 -1.</_><_>23 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 4 -1.</_><_>23 0 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 6 -1.</_><_>22 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 8 -1.</_><_>22 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 6 -1.</_><_>22 1 1 3 2.</_><_>23 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 3 2 14 -1.</_><_>22 10 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 12 -1.</_><_>22 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 1 -1.</_><_>23 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 3 -1.</_><_>23 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 8 -1.</_><_>22 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 7 2 5 -1.</_><_>23 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 8 2 8 -1.</_><_>22 8 1 4 2.</_><_>23 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 8 2 9 -1.</_><_>23 8 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 13 2 2 -1.</_><_>22 13 1 1 2.</_><_>23 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 14 2 2 -1.</_><_>22 14 1 1 2.</_><_>23 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 16 2 8 -1.</_><_>22 20 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 1 6 -1.</_><_>22 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 21 2 2 -1.</_><_>22 21 1 1 2.</_><_>23 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 2 1 6 -1.</_><_>23 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 20 -1.</_><_>23 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 6 1 12 -1.</_><_>23 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 10 1 2 -1.</_><_>23 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 13 1 8 -1.</_><_>23 17 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 14 1 8 -1.</_><_>23 18 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 16 1 2 -1.</_><_>23 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
