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
      <stageThreshold>-1.3702492</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 571 -0.19015452</internalNodes>
          <leafValues>0.65855265 -0.6506986</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.14471737</internalNodes>
          <leafValues>-0.5558425 0.5868371</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.045858808</internalNodes>
          <leafValues>-0.33307907 0.48726597</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.055922735</internalNodes>
          <leafValues>-0.19691242 0.47370046</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.0076965345</internalNodes>
          <leafValues>0.115892634 -0.6064537</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0057802806</internalNodes>
          <leafValues>-0.52056664 0.17587724</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0019012459</internalNodes>
          <leafValues>0.12875016 -0.56458807</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.052235957</internalNodes>
          <leafValues>-0.16120535 0.46387884</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.001715828</internalNodes>
          <leafValues>-0.6021598 0.10696879</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.682078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 60 0.036643125</internalNodes>
          <leafValues>-0.61755484 0.5729134</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.09352054</internalNodes>
          <leafValues>0.40698653 -0.58349276</leafValues></_>
        <_>
          <internalNodes>0 -1 979 -0.040129595</internalNodes>
          <leafValues>0.40399978 -0.47057754</leafValues></_>
        <_>
          <internalNodes>0 -1 768 0.011357275</internalNodes>
          <leafValues>-0.3043384 0.32748067</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.0062594796</internalNodes>
          <leafValues>0.27102825 -0.26153663</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.044832468</internalNodes>
          <leafValues>-0.110662736 0.6556342</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -0.0030377004</internalNodes>
          <leafValues>-0.7634315 0.08922669</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.0007054041</internalNodes>
          <leafValues>-0.44847804 0.12437104</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.03809654</internalNodes>
          <leafValues>-0.2666505 0.23012355</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.032005284</internalNodes>
          <leafValues>0.28005296 -0.23013414</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 -0.017999232</internalNodes>
          <leafValues>-0.38784376 0.1607737</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -6.310473e-05</internalNodes>
          <leafValues>0.1918826 -0.31203386</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.00040103676</internalNodes>
          <leafValues>0.20305936 -0.23832119</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.017007295</internalNodes>
          <leafValues>-0.15727189 0.3200331</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.0013931901</internalNodes>
          <leafValues>-0.31952694 0.15039681</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.019782037</internalNodes>
          <leafValues>0.32829994 -0.15589936</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.4105071</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 65 0.1921406</internalNodes>
          <leafValues>-0.46827587 0.446281</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.282023</internalNodes>
          <leafValues>0.4463483 -0.3720724</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.045244418</internalNodes>
          <leafValues>-0.24550046 0.38109842</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.040341154</internalNodes>
          <leafValues>0.35504168 -0.19438456</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0015219202</internalNodes>
          <leafValues>-0.58715355 0.06563966</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.002228626</internalNodes>
          <leafValues>-0.4447726 0.12154514</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.001951433</internalNodes>
          <leafValues>0.14730096 -0.42555553</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.06881398</internalNodes>
          <leafValues>0.44283956 -0.10556598</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.0014699115</internalNodes>
          <leafValues>-0.47278503 0.09666517</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.0016234254</internalNodes>
          <leafValues>0.20167974 -0.24066928</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 0.0032156608</internalNodes>
          <leafValues>0.090118416 -0.5443662</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.023374856</internalNodes>
          <leafValues>-0.42899185 0.09859331</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.010580156</internalNodes>
          <leafValues>0.076404035 -0.49032468</leafValues></_>
        <_>
          <internalNodes>0 -1 1309 -0.0031000646</internalNodes>
          <leafValues>-0.5578663 0.063985616</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 -0.003673587</internalNodes>
          <leafValues>-0.5696302 0.057555944</leafValues></_>
        <_>
          <internalNodes>0 -1 624 0.056593254</internalNodes>
          <leafValues>-0.17608273 0.21141988</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.17842922</internalNodes>
          <leafValues>0.32213917 -0.12653174</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0028914935</internalNodes>
          <leafValues>-0.68202245 0.045789886</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.0024682526</internalNodes>
          <leafValues>-0.12625252 0.31084067</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.033187427</internalNodes>
          <leafValues>0.28992137 -0.10964865</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.01314559</internalNodes>
          <leafValues>-0.10834623 0.3176126</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.0062793344</internalNodes>
          <leafValues>-0.3656392 0.09146175</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.11842029</internalNodes>
          <leafValues>0.49170157 -0.07292198</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.0013458759</internalNodes>
          <leafValues>0.13997415 -0.24804685</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.009626892</internalNodes>
          <leafValues>0.0945979 -0.4946238</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.037869018</internalNodes>
          <leafValues>-0.12594347 0.3095616</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.06264091</internalNodes>
          <leafValues>-0.048225045 0.71216345</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.004582637</internalNodes>
          <leafValues>0.08714523 -0.5067963</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.019612797</internalNodes>
          <leafValues>-0.17758273 0.20096718</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 0.0039497074</internalNodes>
          <leafValues>0.0839614 -0.4190654</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.005143106</internalNodes>
          <leafValues>-0.51046675 0.06023093</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.3454751</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 63 0.18375814</internalNodes>
          <leafValues>-0.4071763 0.4755368</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -0.06189637</internalNodes>
          <leafValues>0.40468198 -0.22072223</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.16989037</internalNodes>
          <leafValues>0.18722135 -0.3714846</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 -0.0025826115</internalNodes>
          <leafValues>-0.5167758 0.10667267</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 0.0011728525</internalNodes>
          <leafValues>0.16570163 -0.33499107</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.034719694</internalNodes>
          <leafValues>-0.14405727 0.3538735</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.0035629084</internalNodes>
          <leafValues>-0.4862874 0.10172459</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0015167504</internalNodes>
          <leafValues>0.10793372 -0.42551816</leafValues></_>
        <_>
          <internalNodes>0 -1 887 -0.04291229</internalNodes>
          <leafValues>0.42657435 -0.15152897</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.010685297</internalNodes>
          <leafValues>0.11450434 -0.62890434</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.007640321</internalNodes>
          <leafValues>-0.6276752 0.04149727</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 0.017975323</internalNodes>
          <leafValues>-0.1080419 0.3998392</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.0038197036</internalNodes>
          <leafValues>0.19419432 -0.21208148</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.03160757</internalNodes>
          <leafValues>-0.21220915 0.17903708</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0030750148</internalNodes>
          <leafValues>-0.46275085 0.07158715</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.00420258</internalNodes>
          <leafValues>-0.5286172 0.066823356</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.009916068</internalNodes>
          <leafValues>0.2842993 -0.12500119</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.11222553</internalNodes>
          <leafValues>0.48653868 -0.07269335</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.036791623</internalNodes>
          <leafValues>0.39134288 -0.10226359</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0014431858</internalNodes>
          <leafValues>-0.46741286 0.07985013</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.0020935643</internalNodes>
          <leafValues>0.05755151 -0.5498528</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.0043290975</internalNodes>
          <leafValues>0.04423719 -0.6803532</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.1979874</internalNodes>
          <leafValues>-0.3729186 0.078777775</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.028745927</internalNodes>
          <leafValues>-0.39494047 0.0858347</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0023025828</internalNodes>
          <leafValues>0.047330044 -0.5609319</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.015535587</internalNodes>
          <leafValues>-0.10013797 0.34244797</leafValues></_>
        <_>
          <internalNodes>0 -1 1301 -0.00548821</internalNodes>
          <leafValues>-0.46251506 0.06869373</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 0.00029292435</internalNodes>
          <leafValues>-0.103123344 0.30336633</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.0032691672</internalNodes>
          <leafValues>-0.5593129 0.054531816</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.006701911</internalNodes>
          <leafValues>0.06145036 -0.4533289</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.029763756</internalNodes>
          <leafValues>0.04622216 -0.640184</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.061525304</internalNodes>
          <leafValues>-0.20767066 0.15925032</leafValues></_>
        <_>
          <internalNodes>0 -1 1308 -0.003593993</internalNodes>
          <leafValues>-0.40566045 0.06831056</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.05507932</internalNodes>
          <leafValues>0.34128678 -0.08696843</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 0.00507427</internalNodes>
          <leafValues>0.0484075 -0.69521517</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.3433139</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 293 0.052030258</internalNodes>
          <leafValues>-0.31856602 0.43556404</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.047019497</internalNodes>
          <leafValues>0.21909718 -0.41008306</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.24156985</internalNodes>
          <leafValues>0.2805435 -0.29392466</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.0012093453</internalNodes>
          <leafValues>-0.4898535 0.1534247</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.10556187</internalNodes>
          <leafValues>-0.21065806 0.28008544</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.0018805414</internalNodes>
          <leafValues>0.064105585 -0.53597635</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0020177015</internalNodes>
          <leafValues>-0.54756063 0.11142534</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.027646534</internalNodes>
          <leafValues>-0.4849998 0.088965885</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.00097562873</internalNodes>
          <leafValues>0.16568357 -0.29296803</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.0018390735</internalNodes>
          <leafValues>0.17586537 -0.26296192</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.0020515015</internalNodes>
          <leafValues>0.08456926 -0.46350634</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 -0.002267449</internalNodes>
          <leafValues>-0.3979935 0.099724256</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.0018003962</internalNodes>
          <leafValues>0.06112015 -0.50451577</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.017401127</internalNodes>
          <leafValues>0.37659138 -0.089234345</leafValues></_>
        <_>
          <internalNodes>0 -1 1304 -0.005994265</internalNodes>
          <leafValues>-0.3200625 0.099190526</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.03642546</internalNodes>
          <leafValues>-0.06005744 0.58110064</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 -0.00074961793</internalNodes>
          <leafValues>0.19963668 -0.16890559</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.0035614322</internalNodes>
          <leafValues>-0.19854303 0.16949601</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.020934783</internalNodes>
          <leafValues>-0.43661264 0.08065385</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.0036069881</internalNodes>
          <leafValues>-0.44482523 0.06897039</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.004577506</internalNodes>
          <leafValues>0.0643871 -0.5094842</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.019384023</internalNodes>
          <leafValues>0.50003517 -0.06614262</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 -0.009902617</internalNodes>
          <leafValues>-0.36642736 0.08755311</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.0004301035</internalNodes>
          <leafValues>0.104434334 -0.30003265</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.0032679779</internalNodes>
          <leafValues>-0.39835888 0.08180803</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.003157686</internalNodes>
          <leafValues>-0.31328347 0.087650605</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.005226279</internalNodes>
          <leafValues>-0.13781396 0.21989033</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.19479525</internalNodes>
          <leafValues>0.6927481 -0.039045535</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.017722482</internalNodes>
          <leafValues>0.28912506 -0.096536405</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.072814</internalNodes>
          <leafValues>0.7988856 -0.036049858</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.010410586</internalNodes>
          <leafValues>0.15596165 -0.17901532</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0032072864</internalNodes>
          <leafValues>0.06747489 -0.41305855</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 -5.642237e-05</internalNodes>
          <leafValues>0.17589551 -0.15236093</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.0025633387</internalNodes>
          <leafValues>-0.43909124 0.060919333</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.0066802567</internalNodes>
          <leafValues>0.040797587 -0.6042202</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.16675347</internalNodes>
          <leafValues>-0.048674267 0.6117305</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.0038091778</internalNodes>
          <leafValues>-0.07321575 0.34512427</leafValues></_>
        <_>
          <internalNodes>0 -1 1312 -0.00084128336</internalNodes>
          <leafValues>-0.26974264 0.089116745</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.005693716</internalNodes>
          <leafValues>-0.4453296 0.053472552</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.07679656</internalNodes>
          <leafValues>0.045775432 -0.48730692</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.01571932</internalNodes>
          <leafValues>-0.3813375 0.06410635</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.008805132</internalNodes>
          <leafValues>-0.100753896 0.25638977</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.020314205</internalNodes>
          <leafValues>0.3985486 -0.07255572</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.2421478</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 27 0.12668724</internalNodes>
          <leafValues>-0.4503546 0.2802111</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.1967825</internalNodes>
          <leafValues>-0.3433637 0.3159229</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.04157358</internalNodes>
          <leafValues>-0.19860853 0.38581035</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.021417111</internalNodes>
          <leafValues>0.2792387 -0.2249357</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.02444344</internalNodes>
          <leafValues>0.2655261 -0.18705878</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.0023895164</internalNodes>
          <leafValues>0.21634984 -0.22263125</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.018460754</internalNodes>
          <leafValues>-0.41823593 0.08523766</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.014402544</internalNodes>
          <leafValues>0.08105326 -0.4656217</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.28658938</internalNodes>
          <leafValues>0.044718765 -0.7587466</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.051648192</internalNodes>
          <leafValues>-0.37375098 0.09901693</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.011141587</internalNodes>
          <leafValues>0.09901887 -0.3387879</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.00283305</internalNodes>
          <leafValues>-0.37578624 0.09210091</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 0.0015949532</internalNodes>
          <leafValues>0.047395658 -0.6342843</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.00076417346</internalNodes>
          <leafValues>0.11849835 -0.25006464</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.06664722</internalNodes>
          <leafValues>0.5390735 -0.06724199</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.109334804</internalNodes>
          <leafValues>-0.054606028 0.43283656</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.033011485</internalNodes>
          <leafValues>-0.1452614 0.21778083</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.0021064742</internalNodes>
          <leafValues>-0.14780474 0.261697</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.0014193653</internalNodes>
          <leafValues>0.09281373 -0.34904072</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 0.009067094</internalNodes>
          <leafValues>-0.09481768 0.32108176</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.0046291966</internalNodes>
          <leafValues>0.075854965 -0.45353583</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.09110314</internalNodes>
          <leafValues>0.3449001 -0.0925916</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.013398361</internalNodes>
          <leafValues>-0.10746476 0.24784169</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.011434402</internalNodes>
          <leafValues>0.2911923 -0.09959749</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 -0.003891975</internalNodes>
          <leafValues>-0.45197454 0.06690683</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 -0.0029310645</internalNodes>
          <leafValues>0.30363297 -0.091934055</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.0032659548</internalNodes>
          <leafValues>-0.5068653 0.061182078</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.0013832034</internalNodes>
          <leafValues>0.14601304 -0.22004361</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.07260823</internalNodes>
          <leafValues>0.6092236 -0.051174313</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.029370002</internalNodes>
          <leafValues>-0.13410436 0.19387467</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.030802142</internalNodes>
          <leafValues>0.30545503 -0.09751426</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.001664048</internalNodes>
          <leafValues>0.07336911 -0.40704665</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0013243385</internalNodes>
          <leafValues>-0.46826294 0.054759804</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.025054347</internalNodes>
          <leafValues>-0.08342799 0.33120292</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.0024129616</internalNodes>
          <leafValues>-0.10742019 0.24235475</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -5.0897484e-05</internalNodes>
          <leafValues>0.13691454 -0.21952866</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.0021884795</internalNodes>
          <leafValues>-0.32314527 0.075995855</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.02012299</internalNodes>
          <leafValues>-0.409832 0.056043807</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.0033282833</internalNodes>
          <leafValues>0.056654967 -0.43661767</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.8984873</internalNodes>
          <leafValues>-0.7271594 0.030692166</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.0021823444</internalNodes>
          <leafValues>0.062239032 -0.3658404</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.0013333373</internalNodes>
          <leafValues>0.18972361 -0.12098696</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0030126523</internalNodes>
          <leafValues>-0.30680674 0.07887913</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.2127954</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 106 0.012518935</internalNodes>
          <leafValues>-0.29860651 0.31200528</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.040938355</internalNodes>
          <leafValues>0.18303663 -0.4088882</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0034091203</internalNodes>
          <leafValues>-0.5106411 0.092884436</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.067594</internalNodes>
          <leafValues>0.15431988 -0.37088886</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.04783322</internalNodes>
          <leafValues>-0.19185542 0.2455455</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.014100034</internalNodes>
          <leafValues>-0.2081815 0.193462</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.002676838</internalNodes>
          <leafValues>-0.45578688 0.03863071</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0016048434</internalNodes>
          <leafValues>0.13978432 -0.24846415</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.0029024594</internalNodes>
          <leafValues>0.13625455 -0.26241526</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.09981269</internalNodes>
          <leafValues>0.723586 -0.061811943</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 0.0031739823</internalNodes>
          <leafValues>0.08534779 -0.5152061</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.0041738315</internalNodes>
          <leafValues>-0.5640936 0.03244238</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.002670637</internalNodes>
          <leafValues>-0.08898836 0.3239612</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.0019840607</internalNodes>
          <leafValues>0.276097 -0.09522554</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.004938458</internalNodes>
          <leafValues>-0.4935263 0.036781073</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.010580191</internalNodes>
          <leafValues>-0.27459422 0.09288181</leafValues></_>
        <_>
          <internalNodes>0 -1 1299 0.0017553715</internalNodes>
          <leafValues>0.09305662 -0.32216883</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.0011089392</internalNodes>
          <leafValues>0.13073164 -0.2182525</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.0044410825</internalNodes>
          <leafValues>-0.36316368 0.07443416</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.020937264</internalNodes>
          <leafValues>0.05335972 -0.39369175</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.0014177302</internalNodes>
          <leafValues>0.11162953 -0.20595266</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.15213677</internalNodes>
          <leafValues>-0.49568245 0.050424345</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 0.0014671194</internalNodes>
          <leafValues>0.07570732 -0.3235983</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.012127705</internalNodes>
          <leafValues>-0.106257424 0.25272107</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.013932277</internalNodes>
          <leafValues>-0.43300778 0.05605747</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.0026546395</internalNodes>
          <leafValues>-0.49868068 0.0441398</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.0025367513</internalNodes>
          <leafValues>0.32403922 -0.08032128</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0005948541</internalNodes>
          <leafValues>-0.061513413 0.34700862</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.0028565174</internalNodes>
          <leafValues>0.05804303 -0.3995659</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.00038229505</internalNodes>
          <leafValues>0.24298981 -0.088760786</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.004290336</internalNodes>
          <leafValues>-0.37323114 0.060719788</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.00045084115</internalNodes>
          <leafValues>0.096907854 -0.20586002</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.0043348987</internalNodes>
          <leafValues>-0.35424864 0.072435066</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0010454103</internalNodes>
          <leafValues>0.1910402 -0.11263644</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.0028414077</internalNodes>
          <leafValues>-0.32845584 0.07015961</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.08083247</internalNodes>
          <leafValues>0.7047707 -0.035921738</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00049907895</internalNodes>
          <leafValues>-0.08309834 0.25606552</leafValues></_>
        <_>
          <internalNodes>0 -1 1311 -0.0019681053</internalNodes>
          <leafValues>-0.41827154 0.054033305</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.010128353</internalNodes>
          <leafValues>-0.4456151 0.04265856</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.001589292</internalNodes>
          <leafValues>-0.19766702 0.09695801</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.03204523</internalNodes>
          <leafValues>-0.057147566 0.3738486</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.093360536</internalNodes>
          <leafValues>0.026007298 -0.84270614</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.0051545994</internalNodes>
          <leafValues>-0.4194692 0.040947825</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.051917206</internalNodes>
          <leafValues>0.39669916 -0.053709146</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.015568718</internalNodes>
          <leafValues>0.2080494 -0.097838104</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.005760329</internalNodes>
          <leafValues>0.07864274 -0.29027447</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 0.00353876</internalNodes>
          <leafValues>-0.11608536 0.19015776</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.0023141964</internalNodes>
          <leafValues>-0.07723307 0.2771714</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 0.00064383424</internalNodes>
          <leafValues>-0.16944572 0.1263554</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 0.002893215</internalNodes>
          <leafValues>0.060115088 -0.35453495</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.006258297</internalNodes>
          <leafValues>-0.50078416 0.04280717</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.029427238</internalNodes>
          <leafValues>-0.06463505 0.32473117</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.009462199</internalNodes>
          <leafValues>-0.36342636 0.053630654</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0006878709</internalNodes>
          <leafValues>-0.06257506 0.34874848</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.0049984315</internalNodes>
          <leafValues>-0.39877272 0.051452134</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.00997787</internalNodes>
          <leafValues>0.22285329 -0.08413216</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.009799298</internalNodes>
          <leafValues>-0.18531257 0.09994909</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>68</maxWeakCount>
      <stageThreshold>-1.192312</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1031 -0.027281877</internalNodes>
          <leafValues>0.24567664 -0.35330835</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.06899297</internalNodes>
          <leafValues>-0.2989059 0.24810609</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.09439109</internalNodes>
          <leafValues>0.21526104 -0.2581671</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.013252595</internalNodes>
          <leafValues>0.31013867 -0.12277825</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.09318021</internalNodes>
          <leafValues>-0.18398646 0.23581943</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.010112576</internalNodes>
          <leafValues>-0.14430115 0.32152134</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0003078079</internalNodes>
          <leafValues>0.19364347 -0.19100747</leafValues></_>
        <_>
          <internalNodes>0 -1 488 1.1403007e-05</internalNodes>
          <leafValues>-0.113650575 0.21411866</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.041785564</internalNodes>
          <leafValues>0.5067363 -0.06717028</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.0123158535</internalNodes>
          <leafValues>-0.10076861 0.25744674</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.005753159</internalNodes>
          <leafValues>-0.17795973 0.13909584</leafValues></_>
        <_>
          <internalNodes>0 -1 993 0.022040825</internalNodes>
          <leafValues>-0.05919133 0.41043591</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.0011505336</internalNodes>
          <leafValues>-0.33106816 0.08915855</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.00090299966</internalNodes>
          <leafValues>0.11003076 -0.2161498</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.0038021551</internalNodes>
          <leafValues>-0.29458967 0.11552501</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.020722322</internalNodes>
          <leafValues>-0.3604715 0.06660345</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.02078956</internalNodes>
          <leafValues>0.1682829 -0.17452584</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.0014337979</internalNodes>
          <leafValues>0.13867202 -0.1905731</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 0.0005721634</internalNodes>
          <leafValues>-0.08499528 0.3421569</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.0038085096</internalNodes>
          <leafValues>0.063043185 -0.43614268</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.0055766236</internalNodes>
          <leafValues>0.040816545 -0.43072215</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.052620694</internalNodes>
          <leafValues>0.26414493 -0.083053835</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 0.0011953479</internalNodes>
          <leafValues>0.056130342 -0.45790744</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 -0.00036711415</internalNodes>
          <leafValues>0.30786103 -0.07914402</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.03690423</internalNodes>
          <leafValues>-0.059988998 0.329804</leafValues></_>
        <_>
          <internalNodes>0 -1 499 0.03150568</internalNodes>
          <leafValues>-0.06299153 0.37846607</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.061914165</internalNodes>
          <leafValues>0.3110994 -0.074142754</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.0031291367</internalNodes>
          <leafValues>-0.13690282 0.15653652</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.00089239434</internalNodes>
          <leafValues>0.12100714 -0.18315542</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0021774862</internalNodes>
          <leafValues>-0.36251816 0.058260884</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 3.3400793e-05</internalNodes>
          <leafValues>-0.1308792 0.15017658</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.00080170133</internalNodes>
          <leafValues>-0.08032468 0.24472433</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.0027652392</internalNodes>
          <leafValues>-0.4500329 0.0433616</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.00041553393</internalNodes>
          <leafValues>-0.064499885 0.3278402</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.00086801493</internalNodes>
          <leafValues>0.1081472 -0.18607481</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 0.014638105</internalNodes>
          <leafValues>-0.105235815 0.21476187</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.06078536</internalNodes>
          <leafValues>0.3921019 -0.05174845</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.0030275667</internalNodes>
          <leafValues>-0.4037611 0.049503755</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0021388275</internalNodes>
          <leafValues>0.0699634 -0.25221917</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0003171069</internalNodes>
          <leafValues>0.28272328 -0.06843219</leafValues></_>
        <_>
          <internalNodes>0 -1 628 0.005736169</internalNodes>
          <leafValues>0.03488081 -0.61343694</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0061493088</internalNodes>
          <leafValues>-0.47909048 0.032942165</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.0068341494</internalNodes>
          <leafValues>0.27537495 -0.07020515</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.026239702</internalNodes>
          <leafValues>-0.043606453 0.39613074</leafValues></_>
        <_>
          <internalNodes>0 -1 664 1.7302858e-05</internalNodes>
          <leafValues>-0.18641709 0.10851195</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.07553429</internalNodes>
          <leafValues>-0.38231048 0.049416985</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.25068727</internalNodes>
          <leafValues>-0.39533883 0.049588945</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.00013457709</internalNodes>
          <leafValues>-0.108197525 0.16789244</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 0.0018378764</internalNodes>
          <leafValues>0.07768332 -0.30020124</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.10370466</internalNodes>
          <leafValues>0.42181858 -0.043729074</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.0029462082</internalNodes>
          <leafValues>-0.14126554 0.13641639</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.005514388</internalNodes>
          <leafValues>-0.39630252 0.042559985</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.0002725751</internalNodes>
          <leafValues>-0.07086902 0.24296667</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.0015818491</internalNodes>
          <leafValues>-0.29104182 0.058037527</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0002546386</internalNodes>
          <leafValues>-0.06824626 0.24558559</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.021359848</internalNodes>
          <leafValues>0.019932674 -0.89898694</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.009491636</internalNodes>
          <leafValues>0.42842644 -0.041216962</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0021393003</internalNodes>
          <leafValues>-0.4323903 0.048779525</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.004246169</internalNodes>
          <leafValues>0.13230942 -0.11694867</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.19152272</internalNodes>
          <leafValues>0.59749633 -0.0371745</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.0017086775</internalNodes>
          <leafValues>0.1286175 -0.12612401</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.010532163</internalNodes>
          <leafValues>-0.07381045 0.22998895</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0040274253</internalNodes>
          <leafValues>-0.40336257 0.04215263</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 -0.0004118244</internalNodes>
          <leafValues>0.3201866 -0.058111202</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.010286507</internalNodes>
          <leafValues>-0.55786365 0.03441606</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 1.2869454e-05</internalNodes>
          <leafValues>-0.09802082 0.16287719</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.0008963231</internalNodes>
          <leafValues>0.055772178 -0.3130267</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.3440721</internalNodes>
          <leafValues>0.017253922 -0.86574954</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-1.1724638</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 940 0.011812409</internalNodes>
          <leafValues>-0.29786438 0.24903761</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 -0.0031981869</internalNodes>
          <leafValues>0.22226076 -0.282115</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.026739772</internalNodes>
          <leafValues>-0.19821633 0.242086</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.0008230309</internalNodes>
          <leafValues>0.26993707 -0.14363535</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.0017873659</internalNodes>
          <leafValues>0.08031031 -0.2864856</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.006865985</internalNodes>
          <leafValues>0.2508636 -0.13188739</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.0006882313</internalNodes>
          <leafValues>0.14590739 -0.23371576</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.014319765</internalNodes>
          <leafValues>-0.14605449 0.22978033</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 0.019124962</internalNodes>
          <leafValues>-0.063241035 0.38889524</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.087916195</internalNodes>
          <leafValues>-0.087315455 0.3152186</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.0037459615</internalNodes>
          <leafValues>0.18383409 -0.14237343</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.008922471</internalNodes>
          <leafValues>-0.6501447 0.057652522</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.011715881</internalNodes>
          <leafValues>0.29608628 -0.08999745</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0013492027</internalNodes>
          <leafValues>0.117738366 -0.20384629</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.0003541851</internalNodes>
          <leafValues>-0.17463934 0.16835395</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.0053058984</internalNodes>
          <leafValues>-0.08668744 0.32878917</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.014557483</internalNodes>
          <leafValues>0.26160377 -0.0876654</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.043520793</internalNodes>
          <leafValues>-0.10613145 0.26249894</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.01149766</internalNodes>
          <leafValues>0.031344924 -0.59337384</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.0013445758</internalNodes>
          <leafValues>-0.48167732 0.0409663</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.02333444</internalNodes>
          <leafValues>-0.43903393 0.0483149</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0024397594</internalNodes>
          <leafValues>0.16773419 -0.13313152</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.017861616</internalNodes>
          <leafValues>0.4107631 -0.04953724</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.005939316</internalNodes>
          <leafValues>0.03262939 -0.80293673</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.0047650672</internalNodes>
          <leafValues>-0.09414761 0.22514498</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.0044711456</internalNodes>
          <leafValues>0.22380231 -0.10802431</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.008398468</internalNodes>
          <leafValues>-0.5139492 0.038057566</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0021055804</internalNodes>
          <leafValues>0.13873251 -0.14362837</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.34680915</internalNodes>
          <leafValues>-0.025427107 0.78047687</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 2.6257556e-05</internalNodes>
          <leafValues>-0.12741327 0.14767016</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.0069868118</internalNodes>
          <leafValues>-0.87807655 0.019149443</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.012706285</internalNodes>
          <leafValues>0.034455683 -0.45362613</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00059172604</internalNodes>
          <leafValues>0.26052624 -0.0775278</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 0.018669672</internalNodes>
          <leafValues>-0.0841395 0.2245344</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.00044313006</internalNodes>
          <leafValues>0.12946564 -0.14966446</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.074913695</internalNodes>
          <leafValues>0.7012177 -0.025626864</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.006939335</internalNodes>
          <leafValues>-0.321675 0.061443407</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.016454075</internalNodes>
          <leafValues>-0.059007406 0.34423497</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 3.119054e-05</internalNodes>
          <leafValues>-0.08676722 0.20850159</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.010996197</internalNodes>
          <leafValues>-0.5392665 0.03793609</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.0048216</internalNodes>
          <leafValues>-0.52377564 0.029133225</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 0.00032500824</internalNodes>
          <leafValues>-0.059675127 0.27116162</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -0.0020751168</internalNodes>
          <leafValues>-0.36679164 0.047927223</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 0.00040222536</internalNodes>
          <leafValues>-0.07297788 0.24433212</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.0028052554</internalNodes>
          <leafValues>-0.3903624 0.045158956</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -0.00076700794</internalNodes>
          <leafValues>0.23156592 -0.07339432</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.01651363</internalNodes>
          <leafValues>-0.8832154 0.02035295</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0007885676</internalNodes>
          <leafValues>0.07609262 -0.21105176</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.012491714</internalNodes>
          <leafValues>-0.08043021 0.21606082</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.0019310396</internalNodes>
          <leafValues>-0.11723374 0.16671543</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.000258533</internalNodes>
          <leafValues>0.12764958 -0.14824468</leafValues></_>
        <_>
          <internalNodes>0 -1 924 0.01336012</internalNodes>
          <leafValues>-0.08769998 0.21183755</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0054924916</internalNodes>
          <leafValues>0.03475554 -0.5153558</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.19212285</internalNodes>
          <leafValues>0.8004052 -0.024912136</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 0.0071009733</internalNodes>
          <leafValues>-0.07139705 0.24227904</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.0059242034</internalNodes>
          <leafValues>0.022600818 -0.70382446</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.003142916</internalNodes>
          <leafValues>0.021918826 -0.6085829</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.014395298</internalNodes>
          <leafValues>-0.07530182 0.21354829</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.011966817</internalNodes>
          <leafValues>0.25100788 -0.06891135</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.006879989</internalNodes>
          <leafValues>0.039661918 -0.4273227</leafValues></_>
        <_>
          <internalNodes>0 -1 0 -0.0010732983</internalNodes>
          <leafValues>-0.3107091 0.052821726</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.00038965436</internalNodes>
          <leafValues>-0.067950845 0.2633526</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 -0.0089207785</internalNodes>
          <leafValues>-0.5691976 0.02841287</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.004653518</internalNodes>
          <leafValues>0.2204365 -0.07255404</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.012431949</internalNodes>
          <leafValues>-0.54386413 0.032812245</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.015313026</internalNodes>
          <leafValues>0.21062887 -0.07834772</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.0029727984</internalNodes>
          <leafValues>-0.070216805 0.24680783</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>81</maxWeakCount>
      <stageThreshold>-1.1259836</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 377 0.044269364</internalNodes>
          <leafValues>-0.21357164 0.27358833</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.047255002</internalNodes>
          <leafValues>0.17968598 -0.2840668</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0036156322</internalNodes>
          <leafValues>0.2597359 -0.16296947</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.0035354753</internalNodes>
          <leafValues>0.1817118 -0.21574943</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.0073025515</internalNodes>
          <leafValues>-0.16292705 0.2546284</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 1.2855307e-05</internalNodes>
          <leafValues>-0.15043423 0.22336999</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.016915027</internalNodes>
          <leafValues>0.19552556 -0.15897135</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.019523967</internalNodes>
          <leafValues>0.41420987 -0.037230108</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.19790861</internalNodes>
          <leafValues>-0.1712999 0.1466382</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -4.822974e-05</internalNodes>
          <leafValues>0.16645475 -0.1568287</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.0048434716</internalNodes>
          <leafValues>-0.12568745 0.23553906</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.011835715</internalNodes>
          <leafValues>0.05092748 -0.7073814</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.012071396</internalNodes>
          <leafValues>0.219599 -0.11249108</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.01447887</internalNodes>
          <leafValues>-0.07169211 0.27724937</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.0013945856</internalNodes>
          <leafValues>0.10190257 -0.23035671</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.011459455</internalNodes>
          <leafValues>-0.13828576 0.17194526</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.025750387</internalNodes>
          <leafValues>0.3845356 -0.06583708</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.021361142</internalNodes>
          <leafValues>0.029877087 -0.8122512</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.0006414049</internalNodes>
          <leafValues>0.18379064 -0.116098806</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.008164309</internalNodes>
          <leafValues>0.23617855 -0.09978488</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 0.0017586665</internalNodes>
          <leafValues>-0.11508634 0.20638303</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.009005214</internalNodes>
          <leafValues>0.032522593 -0.72462565</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.0011316256</internalNodes>
          <leafValues>-0.21424757 0.082000576</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.016971624</internalNodes>
          <leafValues>0.020112801 -0.8139345</leafValues></_>
        <_>
          <internalNodes>0 -1 761 0.0028564492</internalNodes>
          <leafValues>-0.090436086 0.21689695</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.011988422</internalNodes>
          <leafValues>-0.82482105 0.029159103</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.01137406</internalNodes>
          <leafValues>0.16487764 -0.11405316</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0029250267</internalNodes>
          <leafValues>-0.46502188 0.045059286</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.007613143</internalNodes>
          <leafValues>0.019106654 -0.76864207</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.40389162</internalNodes>
          <leafValues>0.015828392 -0.86947334</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0015405158</internalNodes>
          <leafValues>0.092954956 -0.17497149</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.027528245</internalNodes>
          <leafValues>-0.04422828 0.42966565</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.30715978</internalNodes>
          <leafValues>-0.030041188 0.62198013</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 0.0007872865</internalNodes>
          <leafValues>-0.106574506 0.16821766</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.003447031</internalNodes>
          <leafValues>0.042713307 -0.38735172</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.080212936</internalNodes>
          <leafValues>0.7365142 -0.024155833</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 0.011647657</internalNodes>
          <leafValues>-0.07926106 0.20514058</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.011664972</internalNodes>
          <leafValues>0.14673772 -0.15179141</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.0015535192</internalNodes>
          <leafValues>0.1044141 -0.18604927</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.01681681</internalNodes>
          <leafValues>0.31187716 -0.05566372</leafValues></_>
        <_>
          <internalNodes>0 -1 634 0.015584782</internalNodes>
          <leafValues>0.07125106 -0.30923337</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.40392065</internalNodes>
          <leafValues>0.58822787 -0.034994293</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.014455574</internalNodes>
          <leafValues>-0.066675134 0.22997761</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 0.0045279856</internalNodes>
          <leafValues>0.034443535 -0.44777647</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.014508063</internalNodes>
          <leafValues>0.23819982 -0.07662398</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.007028651</internalNodes>
          <leafValues>-0.11436389 0.20431265</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.021931253</internalNodes>
          <leafValues>0.29184535 -0.07332144</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.0059811743</internalNodes>
          <leafValues>0.042472932 -0.4467731</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.3658414</internalNodes>
          <leafValues>0.5373621 -0.034897007</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.0125561105</internalNodes>
          <leafValues>0.027818616 -0.7352586</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.008394718</internalNodes>
          <leafValues>0.23286399 -0.07550882</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.0055696955</internalNodes>
          <leafValues>-0.45635554 0.03323457</leafValues></_>
        <_>
          <internalNodes>0 -1 942 0.0037170907</internalNodes>
          <leafValues>-0.10343576 0.14445113</leafValues></_>
        <_>
          <internalNodes>0 -1 933 -0.0035046067</internalNodes>
          <leafValues>0.20582554 -0.07623508</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.009744127</internalNodes>
          <leafValues>-0.05825298 0.28734395</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.00916809</internalNodes>
          <leafValues>0.02807837 -0.5951865</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0013703457</internalNodes>
          <leafValues>-0.43160135 0.033061896</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -3.1274085e-05</internalNodes>
          <leafValues>0.16314815 -0.09544922</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.00053004886</internalNodes>
          <leafValues>0.24418175 -0.06046343</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.29792184</internalNodes>
          <leafValues>0.43312174 -0.03344529</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.047642194</internalNodes>
          <leafValues>-0.03569247 0.42977765</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.00048471784</internalNodes>
          <leafValues>-0.05802134 0.24217097</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 -0.016894693</internalNodes>
          <leafValues>-0.72489166 0.023300486</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.0016916682</internalNodes>
          <leafValues>-0.10913536 0.1295488</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.0010052683</internalNodes>
          <leafValues>0.12344427 -0.13161978</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0003865122</internalNodes>
          <leafValues>-0.13411798 0.1377182</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.002267199</internalNodes>
          <leafValues>0.07176151 -0.23144795</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0007733455</internalNodes>
          <leafValues>-0.25208125 0.05745029</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.015943564</internalNodes>
          <leafValues>-0.06349956 0.2513085</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.0012515374</internalNodes>
          <leafValues>-0.08789969 0.17766409</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.0008790846</internalNodes>
          <leafValues>0.10953499 -0.14239208</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.025403239</internalNodes>
          <leafValues>0.44838417 -0.0385307</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0024275596</internalNodes>
          <leafValues>0.10118257 -0.15126027</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.018843494</internalNodes>
          <leafValues>-0.079116136 0.22922026</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.0190766</internalNodes>
          <leafValues>0.3099073 -0.049483087</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.01887643</internalNodes>
          <leafValues>-0.07501717 0.21240947</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.0033698475</internalNodes>
          <leafValues>0.020668078 -0.6632656</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.0070073097</internalNodes>
          <leafValues>-0.54894996 0.024418665</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.10259196</internalNodes>
          <leafValues>0.7012111 -0.022778427</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.008603494</internalNodes>
          <leafValues>-0.47510794 0.032918494</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.011530113</internalNodes>
          <leafValues>0.18888675 -0.07834986</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>93</maxWeakCount>
      <stageThreshold>-1.129703</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 400 -0.39220038</internalNodes>
          <leafValues>0.37265712 -0.14886579</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.06049917</internalNodes>
          <leafValues>-0.19703944 0.22470157</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.002520721</internalNodes>
          <leafValues>0.22622608 -0.1378913</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.003622821</internalNodes>
          <leafValues>0.12192916 -0.21402238</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.007698446</internalNodes>
          <leafValues>0.2545657 -0.08538693</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.0051424853</internalNodes>
          <leafValues>-0.40933865 0.04387582</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.009458882</internalNodes>
          <leafValues>0.23555481 -0.09246291</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.008577252</internalNodes>
          <leafValues>-0.10212535 0.23118412</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.022719655</internalNodes>
          <leafValues>0.27173707 -0.10169059</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.0006324469</internalNodes>
          <leafValues>0.10503774 -0.17459388</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.0022902673</internalNodes>
          <leafValues>-0.2695482 0.08105658</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.051667035</internalNodes>
          <leafValues>0.61776197 -0.028661802</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.002232003</internalNodes>
          <leafValues>-0.30416298 0.056555025</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.013398547</internalNodes>
          <leafValues>-0.26517877 0.06642133</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.2848633</internalNodes>
          <leafValues>-0.5484293 0.03621133</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.0015159108</internalNodes>
          <leafValues>0.11855868 -0.15673557</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0030838782</internalNodes>
          <leafValues>-0.28617916 0.053951323</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.010743926</internalNodes>
          <leafValues>-0.26551542 0.06642819</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.13422635</internalNodes>
          <leafValues>0.0507031 -0.32050458</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.020490564</internalNodes>
          <leafValues>0.37961328 -0.04431747</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.00018432482</internalNodes>
          <leafValues>0.09879544 -0.19692056</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.095252305</internalNodes>
          <leafValues>0.67080957 -0.027247231</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -0.0098229</internalNodes>
          <leafValues>0.15968294 -0.11261485</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.0077211317</internalNodes>
          <leafValues>0.22756594 -0.069736734</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.0070030615</internalNodes>
          <leafValues>-0.07586468 0.20044237</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.007129928</internalNodes>
          <leafValues>0.019381646 -0.7383459</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 0.003000915</internalNodes>
          <leafValues>-0.10652604 0.14806172</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.007323989</internalNodes>
          <leafValues>0.042831935 -0.3873296</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.003445615</internalNodes>
          <leafValues>0.022911688 -0.5798258</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.0014176327</internalNodes>
          <leafValues>0.15429038 -0.10159561</leafValues></_>
        <_>
          <internalNodes>0 -1 921 -0.0016476423</internalNodes>
          <leafValues>0.10101455 -0.17482021</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.011363605</internalNodes>
          <leafValues>-0.059174012 0.28584614</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0013280394</internalNodes>
          <leafValues>-0.23187217 0.07419821</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.0036153425</internalNodes>
          <leafValues>0.028114168 -0.48207664</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.00047987862</internalNodes>
          <leafValues>0.21393156 -0.06919805</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.008144984</internalNodes>
          <leafValues>0.020188784 -0.7403806</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.006881313</internalNodes>
          <leafValues>-0.07651908 0.20176238</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.01240717</internalNodes>
          <leafValues>0.21547715 -0.09733932</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.0041809767</internalNodes>
          <leafValues>0.037451625 -0.39582196</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0034008643</internalNodes>
          <leafValues>-0.45843533 0.030165412</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.0030616808</internalNodes>
          <leafValues>0.06692016 -0.21841523</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.031975385</internalNodes>
          <leafValues>0.34425524 -0.051353525</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 0.0025452608</internalNodes>
          <leafValues>-0.10283548 0.14494063</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.0005360127</internalNodes>
          <leafValues>0.1122782 -0.15347609</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.0007604058</internalNodes>
          <leafValues>0.06922843 -0.21644539</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.010451164</internalNodes>
          <leafValues>-0.7675377 0.01807288</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.33711356</internalNodes>
          <leafValues>0.61255294 -0.028744685</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.0046893284</internalNodes>
          <leafValues>-0.05543014 0.24367432</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.007488652</internalNodes>
          <leafValues>-0.054047372 0.3020948</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 3.194039e-05</internalNodes>
          <leafValues>-0.1309613 0.1268808</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.020037666</internalNodes>
          <leafValues>-0.091549605 0.16393831</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 0.004493483</internalNodes>
          <leafValues>0.03518511 -0.47872585</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 0.00028745414</internalNodes>
          <leafValues>-0.07371467 0.2195804</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.120149985</internalNodes>
          <leafValues>0.87310016 -0.01446935</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.004700855</internalNodes>
          <leafValues>-0.11026669 0.12366015</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.0060598757</internalNodes>
          <leafValues>0.050405502 -0.2591544</leafValues></_>
        <_>
          <internalNodes>0 -1 900 0.004121748</internalNodes>
          <leafValues>0.051295355 -0.26573458</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0038816973</internalNodes>
          <leafValues>0.109109044 -0.13371244</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0010185811</internalNodes>
          <leafValues>0.1639983 -0.089497976</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.0032844013</internalNodes>
          <leafValues>0.03615412 -0.50159913</leafValues></_>
        <_>
          <internalNodes>0 -1 432 3.42639e-05</internalNodes>
          <leafValues>-0.12365426 0.13195036</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0021296092</internalNodes>
          <leafValues>-0.46375895 0.032833572</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.00034280113</internalNodes>
          <leafValues>-0.064044364 0.24568525</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.00041085313</internalNodes>
          <leafValues>0.26268256 -0.048208244</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 0.0018548254</internalNodes>
          <leafValues>0.026937058 -0.578835</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 0.0088592</internalNodes>
          <leafValues>0.016870322 -0.66075456</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.0488618</internalNodes>
          <leafValues>-0.028954912 0.48258543</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.000105230465</internalNodes>
          <leafValues>0.0855568 -0.17246215</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.018346492</internalNodes>
          <leafValues>0.29971898 -0.048093427</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.001975534</internalNodes>
          <leafValues>-0.3612702 0.041767254</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 0.00030031652</internalNodes>
          <leafValues>-0.07423029 0.1985076</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.0042197835</internalNodes>
          <leafValues>-0.50244856 0.02811558</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -2.9053286e-05</internalNodes>
          <leafValues>0.15726224 -0.091879964</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0075732963</internalNodes>
          <leafValues>-0.53652316 0.025617657</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.042897858</internalNodes>
          <leafValues>-0.091360964 0.15552679</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 -0.0014719056</internalNodes>
          <leafValues>0.17077956 -0.08131379</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.009061203</internalNodes>
          <leafValues>-0.5837055 0.023364792</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.003431812</internalNodes>
          <leafValues>0.0176055 -0.6514931</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.023514595</internalNodes>
          <leafValues>-0.30579618 0.04059791</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.00064347906</internalNodes>
          <leafValues>0.08937778 -0.15989016</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -2.8771265e-05</internalNodes>
          <leafValues>0.10741639 -0.12753935</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.003908129</internalNodes>
          <leafValues>-0.09007794 0.17265362</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0045554107</internalNodes>
          <leafValues>-0.4453912 0.034446273</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0004538917</internalNodes>
          <leafValues>0.2947449 -0.05231142</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.45476276</internalNodes>
          <leafValues>-0.015842797 0.78485197</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 -0.0018035439</internalNodes>
          <leafValues>-0.7819237 0.021837778</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0041008424</internalNodes>
          <leafValues>0.2254774 -0.06282526</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.007690533</internalNodes>
          <leafValues>0.0247419 -0.5759329</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.01645337</internalNodes>
          <leafValues>-0.75123525 0.013714169</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 -0.009745693</internalNodes>
          <leafValues>0.32957718 -0.03830727</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.00015180928</internalNodes>
          <leafValues>-0.100119166 0.17515422</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.0032182424</internalNodes>
          <leafValues>0.04579411 -0.3069995</leafValues></_>
        <_>
          <internalNodes>0 -1 970 0.007440199</internalNodes>
          <leafValues>-0.08503541 0.16013682</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>95</maxWeakCount>
      <stageThreshold>-1.066047</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 89 0.049554776</internalNodes>
          <leafValues>-0.20329322 0.23822714</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.039873518</internalNodes>
          <leafValues>-0.19008222 0.18312389</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.19474146</internalNodes>
          <leafValues>0.058408957 -0.44250754</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.018258449</internalNodes>
          <leafValues>0.09798385 -0.2900927</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 0.001972907</internalNodes>
          <leafValues>0.11786319 -0.27339998</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.010137105</internalNodes>
          <leafValues>-0.32994398 0.053622592</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.0012790181</internalNodes>
          <leafValues>0.0996009 -0.23765852</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.0016199485</internalNodes>
          <leafValues>-0.31267956 0.055515386</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.013302073</internalNodes>
          <leafValues>0.29733324 -0.10545674</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.025862943</internalNodes>
          <leafValues>-0.10248599 0.22727321</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.000503165</internalNodes>
          <leafValues>0.32518744 -0.07783083</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.0012899012</internalNodes>
          <leafValues>0.118236184 -0.17563784</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.007863531</internalNodes>
          <leafValues>-0.29902577 0.046352014</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.0022989656</internalNodes>
          <leafValues>-0.44736537 0.03929657</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.009348385</internalNodes>
          <leafValues>-0.069791 0.24777526</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.0013195605</internalNodes>
          <leafValues>0.07671735 -0.20525913</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.0023095966</internalNodes>
          <leafValues>-0.18167318 0.1074085</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.023315972</internalNodes>
          <leafValues>-0.347274 0.038388524</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.564039</internalNodes>
          <leafValues>0.035144627 -0.49395466</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.003059839</internalNodes>
          <leafValues>-0.5483861 0.025406536</leafValues></_>
        <_>
          <internalNodes>0 -1 362 2.5691741e-05</internalNodes>
          <leafValues>-0.1213827 0.12924153</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.00033726997</internalNodes>
          <leafValues>-0.068034865 0.24490343</leafValues></_>
        <_>
          <internalNodes>0 -1 1300 -0.004590843</internalNodes>
          <leafValues>-0.33899406 0.054005083</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.00066527247</internalNodes>
          <leafValues>0.08601417 -0.17300385</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.012391044</internalNodes>
          <leafValues>0.17871098 -0.099441856</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.0012865406</internalNodes>
          <leafValues>-0.34484395 0.04480464</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 0.0008395521</internalNodes>
          <leafValues>-0.04117823 0.44284827</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.0053318264</internalNodes>
          <leafValues>-0.2413005 0.06518713</leafValues></_>
        <_>
          <internalNodes>0 -1 1307 0.0035411392</internalNodes>
          <leafValues>0.052401833 -0.27808288</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00027628994</internalNodes>
          <leafValues>0.20101964 -0.07767365</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.00062949845</internalNodes>
          <leafValues>-0.033093635 0.36477506</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.07192989</internalNodes>
          <leafValues>0.57199115 -0.024162497</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.0021411662</internalNodes>
          <leafValues>0.108816735 -0.15540347</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.0020705555</internalNodes>
          <leafValues>0.043644097 -0.31180415</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.031916663</internalNodes>
          <leafValues>-0.09436927 0.14828908</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.089607194</internalNodes>
          <leafValues>0.5365474 -0.026155226</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.020057373</internalNodes>
          <leafValues>0.2740313 -0.04798828</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.017635942</internalNodes>
          <leafValues>0.23976487 -0.064011544</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00533986</internalNodes>
          <leafValues>-0.2775865 0.053829614</leafValues></_>
        <_>
          <internalNodes>0 -1 996 0.0027831432</internalNodes>
          <leafValues>0.07318554 -0.22193348</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.0003417398</internalNodes>
          <leafValues>-0.059811812 0.24833989</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.002818191</internalNodes>
          <leafValues>0.034119774 -0.38058043</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.00039311254</internalNodes>
          <leafValues>-0.06524472 0.21478108</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.0019942983</internalNodes>
          <leafValues>-0.32418898 0.0402789</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.0015346378</internalNodes>
          <leafValues>0.047503315 -0.2614819</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.021007873</internalNodes>
          <leafValues>-0.0714536 0.19272728</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.034187216</internalNodes>
          <leafValues>0.2603953 -0.050214652</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0058108317</internalNodes>
          <leafValues>-0.48981878 0.030853484</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.004453783</internalNodes>
          <leafValues>0.06315659 -0.19764142</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.12049231</internalNodes>
          <leafValues>0.019830782 -0.71131694</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.0014747556</internalNodes>
          <leafValues>-0.09194075 0.15123162</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.0050444165</internalNodes>
          <leafValues>-0.036958143 0.36655536</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.42502648</internalNodes>
          <leafValues>0.026787324 -0.48874018</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.0013845742</internalNodes>
          <leafValues>-0.26775554 0.051673878</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0035155462</internalNodes>
          <leafValues>-0.25572482 0.049317937</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 0.000456404</internalNodes>
          <leafValues>-0.05444031 0.25000107</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.0033418252</internalNodes>
          <leafValues>-0.32311946 0.045362707</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.818701</internalNodes>
          <leafValues>-0.8842504 0.013943328</leafValues></_>
        <_>
          <internalNodes>0 -1 550 9.5559364e-05</internalNodes>
          <leafValues>-0.100068755 0.12909895</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.03131084</internalNodes>
          <leafValues>0.34791946 -0.03971436</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 0.0047117127</internalNodes>
          <leafValues>0.039118744 -0.35209167</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.104710296</internalNodes>
          <leafValues>0.012728655 -0.8244942</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.013804233</internalNodes>
          <leafValues>-0.06302099 0.2042118</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.02410599</internalNodes>
          <leafValues>0.23396778 -0.055895485</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.004129134</internalNodes>
          <leafValues>-0.30652896 0.042713583</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.035526194</internalNodes>
          <leafValues>0.22722273 -0.05872852</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.008577917</internalNodes>
          <leafValues>-0.33023846 0.039268993</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.0004445105</internalNodes>
          <leafValues>0.2775439 -0.04576396</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.0017631908</internalNodes>
          <leafValues>-0.37386698 0.037512638</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -2.4694844e-05</internalNodes>
          <leafValues>0.12646475 -0.1115464</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.00017293097</internalNodes>
          <leafValues>-0.106818005 0.12600587</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.03825867</internalNodes>
          <leafValues>-0.2023983 0.062122982</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0121319</internalNodes>
          <leafValues>0.13079168 -0.10430339</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.008031096</internalNodes>
          <leafValues>-0.08446909 0.14448905</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.001928328</internalNodes>
          <leafValues>0.09837408 -0.14900772</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.0032548322</internalNodes>
          <leafValues>-0.27360302 0.059257634</leafValues></_>
        <_>
          <internalNodes>0 -1 845 0.028194748</internalNodes>
          <leafValues>-0.102575876 0.1271412</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.016608562</internalNodes>
          <leafValues>0.5180488 -0.023790233</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.09432194</internalNodes>
          <leafValues>0.5055658 -0.023858812</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.0005354319</internalNodes>
          <leafValues>0.32434848 -0.037591845</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.00013990984</internalNodes>
          <leafValues>0.10559047 -0.12330039</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -2.88306e-05</internalNodes>
          <leafValues>0.1404254 -0.098883174</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.5367724</internalNodes>
          <leafValues>0.8491741 -0.012355935</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.005128191</internalNodes>
          <leafValues>0.028814774 -0.4932952</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 0.0035410915</internalNodes>
          <leafValues>-0.08786953 0.1358795</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0010921344</internalNodes>
          <leafValues>-0.18775482 0.060833637</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 2.833292e-05</internalNodes>
          <leafValues>-0.084579736 0.15122698</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 0.0010682802</internalNodes>
          <leafValues>-0.10175111 0.12834306</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.0007340497</internalNodes>
          <leafValues>-0.037390735 0.32579243</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.0021948502</internalNodes>
          <leafValues>-0.2847499 0.043763697</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.016087292</internalNodes>
          <leafValues>0.5414487 -0.02342126</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 1.1834948e-05</internalNodes>
          <leafValues>-0.1050101 0.11497465</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.005771594</internalNodes>
          <leafValues>0.025841726 -0.44247973</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.000617916</internalNodes>
          <leafValues>-0.037606932 0.31994078</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.0015116362</internalNodes>
          <leafValues>0.039523765 -0.30507225</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2235032</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 19 0.010112589</internalNodes>
          <leafValues>-0.14408141 0.25259516</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0032521626</internalNodes>
          <leafValues>0.23163298 -0.1443565</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 0.030345827</internalNodes>
          <leafValues>-0.2136618 0.14969113</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.0037920568</internalNodes>
          <leafValues>0.18651977 -0.13740756</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.0014980165</internalNodes>
          <leafValues>0.09953098 -0.23612599</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.0021517174</internalNodes>
          <leafValues>-0.2560803 0.09146944</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 0.019516613</internalNodes>
          <leafValues>-0.05733231 0.28576818</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.008629173</internalNodes>
          <leafValues>-0.12068318 0.16102055</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.06920847</internalNodes>
          <leafValues>-0.07432326 0.36097947</leafValues></_>
        <_>
          <internalNodes>0 -1 545 0.0050636595</internalNodes>
          <leafValues>-0.08864684 0.20578659</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.040074512</internalNodes>
          <leafValues>0.22317132 -0.09000205</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 1.2058335e-05</internalNodes>
          <leafValues>-0.15005761 0.13323994</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.005344237</internalNodes>
          <leafValues>-0.11301947 0.15878123</leafValues></_>
        <_>
          <internalNodes>0 -1 939 0.0032432214</internalNodes>
          <leafValues>0.056335993 -0.32891065</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.0007967114</internalNodes>
          <leafValues>0.07000043 -0.19715947</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.020064615</internalNodes>
          <leafValues>0.40894446 -0.051114384</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.0070103114</internalNodes>
          <leafValues>0.20234863 -0.08604725</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 0.0015630786</internalNodes>
          <leafValues>-0.07049711 0.2438511</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.006493412</internalNodes>
          <leafValues>-0.46403143 0.03210044</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.0005113544</internalNodes>
          <leafValues>0.08823431 -0.16654845</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.07320547</internalNodes>
          <leafValues>-0.10568927 0.15225069</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.011026733</internalNodes>
          <leafValues>0.16940008 -0.10616243</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.0022690028</internalNodes>
          <leafValues>0.038960375 -0.493886</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.026658706</internalNodes>
          <leafValues>0.59929276 -0.030513238</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.0005893743</internalNodes>
          <leafValues>0.07792361 -0.18468753</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.010641336</internalNodes>
          <leafValues>-0.12950614 0.10038796</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 0.0063378345</internalNodes>
          <leafValues>0.011010083 -0.754802</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0018074038</internalNodes>
          <leafValues>-0.29102013 0.035658147</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.00032295397</internalNodes>
          <leafValues>-0.06029877 0.21999463</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.0060664965</internalNodes>
          <leafValues>0.02534786 -0.49658152</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.00025050945</internalNodes>
          <leafValues>0.14799751 -0.08101267</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 0.0026319572</internalNodes>
          <leafValues>0.032370728 -0.41269842</leafValues></_>
        <_>
          <internalNodes>0 -1 1313 2.7485296e-05</internalNodes>
          <leafValues>-0.10554232 0.10910937</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.025319792</internalNodes>
          <leafValues>0.16203104 -0.06511185</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0007302759</internalNodes>
          <leafValues>0.087900564 -0.14674723</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.0023963237</internalNodes>
          <leafValues>-0.048978314 0.2759118</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.00049512956</internalNodes>
          <leafValues>0.08726458 -0.1493589</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.4769233</internalNodes>
          <leafValues>-0.02170149 0.6543007</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.010659574</internalNodes>
          <leafValues>0.17824723 -0.0665075</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.000306944</internalNodes>
          <leafValues>-0.053098977 0.2223423</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 0.002357248</internalNodes>
          <leafValues>0.038150042 -0.32310012</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.036765523</internalNodes>
          <leafValues>-0.02768067 0.43113112</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0047245137</internalNodes>
          <leafValues>-0.8012616 0.015260029</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.0048243627</internalNodes>
          <leafValues>-0.5826304 0.015729113</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.09369205</internalNodes>
          <leafValues>0.6668532 -0.018026562</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.1953614</internalNodes>
          <leafValues>-0.021780157 0.44977894</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0043543912</internalNodes>
          <leafValues>-0.43188 0.027956782</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.00043229028</internalNodes>
          <leafValues>0.233307 -0.050508242</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.0009643091</internalNodes>
          <leafValues>-0.070318975 0.159445</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.0004083544</internalNodes>
          <leafValues>0.07259823 -0.15460128</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.029778117</internalNodes>
          <leafValues>0.1435766 -0.08881256</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.006140149</internalNodes>
          <leafValues>-0.065078184 0.19295104</leafValues></_>
        <_>
          <internalNodes>0 -1 647 -0.0011770397</internalNodes>
          <leafValues>0.13256468 -0.097185425</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.010776766</internalNodes>
          <leafValues>0.18846633 -0.05952161</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.003562217</internalNodes>
          <leafValues>0.024202209 -0.5263846</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.11803732</internalNodes>
          <leafValues>0.023094837 -0.4032964</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.0022120555</internalNodes>
          <leafValues>-0.09833258 0.121595375</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -2.8527538e-05</internalNodes>
          <leafValues>0.13428997 -0.09449963</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.017200034</internalNodes>
          <leafValues>0.018474273 -0.6066566</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0023206759</internalNodes>
          <leafValues>-0.26036075 0.041897375</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.010743184</internalNodes>
          <leafValues>-0.51555246 0.019429225</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -0.005998454</internalNodes>
          <leafValues>0.2743137 -0.04124079</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.18567377</internalNodes>
          <leafValues>0.06635473 -0.1701307</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.046166345</internalNodes>
          <leafValues>-0.15617722 0.07566113</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.2640254</internalNodes>
          <leafValues>0.013847964 -0.64798903</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.017308196</internalNodes>
          <leafValues>0.25442967 -0.043588623</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.00012778578</internalNodes>
          <leafValues>-0.10186801 0.10477154</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0022853478</internalNodes>
          <leafValues>-0.4350295 0.025447201</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 -0.010054346</internalNodes>
          <leafValues>-0.6246 0.014190445</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.03983203</internalNodes>
          <leafValues>0.37045398 -0.031871136</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 -0.0020044264</internalNodes>
          <leafValues>0.16978915 -0.058994308</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 0.018803433</internalNodes>
          <leafValues>-0.024281656 0.4214468</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.0017102333</internalNodes>
          <leafValues>0.03274319 -0.36432377</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 -0.010060508</internalNodes>
          <leafValues>0.16725616 -0.083240695</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 0.0017168412</internalNodes>
          <leafValues>-0.062174372 0.17191973</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.0021206872</internalNodes>
          <leafValues>-0.23392175 0.04787951</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.014131775</internalNodes>
          <leafValues>0.13962619 -0.08244852</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.0038426633</internalNodes>
          <leafValues>-0.28309956 0.03912315</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0020364125</internalNodes>
          <leafValues>-0.16782814 0.06309924</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.00018725995</internalNodes>
          <leafValues>-0.069412366 0.16258521</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.00023864637</internalNodes>
          <leafValues>0.1068633 -0.09675375</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.019720232</internalNodes>
          <leafValues>0.4718414 -0.024595436</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.0043614986</internalNodes>
          <leafValues>0.020435156 -0.6898801</leafValues></_>
        <_>
          <internalNodes>0 -1 766 0.009748183</internalNodes>
          <leafValues>0.008507176 -0.8201052</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.05575373</internalNodes>
          <leafValues>-0.4637402 0.020253293</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.0003458709</internalNodes>
          <leafValues>0.21913834 -0.051118217</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.008217482</internalNodes>
          <leafValues>-0.61726665 0.020268224</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.003296843</internalNodes>
          <leafValues>0.024214698 -0.38707283</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00028545607</internalNodes>
          <leafValues>0.18177778 -0.061390147</leafValues></_>
        <_>
          <internalNodes>0 -1 869 0.004356243</internalNodes>
          <leafValues>0.03016451 -0.34219795</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0967736</internalNodes>
          <leafValues>0.28570852 -0.038437717</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.0051679397</internalNodes>
          <leafValues>-0.06571078 0.18459871</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.016658429</internalNodes>
          <leafValues>-0.055005968 0.20311712</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.014957035</internalNodes>
          <leafValues>0.017633636 -0.6991886</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.013936333</internalNodes>
          <leafValues>-0.7992403 0.010191183</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.011769608</internalNodes>
          <leafValues>-0.30064076 0.035329483</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.19400664</internalNodes>
          <leafValues>0.061262716 -0.21348026</leafValues></_>
        <_>
          <internalNodes>0 -1 972 -0.0023899549</internalNodes>
          <leafValues>0.20809095 -0.06552808</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.0023190433</internalNodes>
          <leafValues>-0.20694512 0.05661008</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.0048618447</internalNodes>
          <leafValues>-0.0571051 0.19737622</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2566345</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 501 0.033519402</internalNodes>
          <leafValues>-0.11389961 0.2723449</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.009590639</internalNodes>
          <leafValues>0.21970987 -0.112906426</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.0024116947</internalNodes>
          <leafValues>0.12793432 -0.18575928</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.02219471</internalNodes>
          <leafValues>0.26225844 -0.108892396</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.12190265</internalNodes>
          <leafValues>0.12341028 -0.18351732</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.0005607947</internalNodes>
          <leafValues>-0.2868945 0.047585975</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.008594971</internalNodes>
          <leafValues>-0.45353147 0.026627272</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -3.1396296e-05</internalNodes>
          <leafValues>0.14310744 -0.121408224</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.012457686</internalNodes>
          <leafValues>-0.09098339 0.1693025</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0109960865</internalNodes>
          <leafValues>0.20033795 -0.111578085</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0040450627</internalNodes>
          <leafValues>0.3216282 -0.034001913</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.002635341</internalNodes>
          <leafValues>0.10281784 -0.14745587</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.017075488</internalNodes>
          <leafValues>-0.13187766 0.1441131</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.0014738841</internalNodes>
          <leafValues>0.052759036 -0.23482604</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.002932543</internalNodes>
          <leafValues>-0.22655842 0.08070278</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.00049305777</internalNodes>
          <leafValues>-0.042767942 0.3277352</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.0076942276</internalNodes>
          <leafValues>-0.06751063 0.20389324</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 0.038695768</internalNodes>
          <leafValues>0.0353315 -0.39076924</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.0037522365</internalNodes>
          <leafValues>0.04933432 -0.26356688</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.000513683</internalNodes>
          <leafValues>0.086419165 -0.17278881</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.011337891</internalNodes>
          <leafValues>-0.03392264 0.44776946</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 0.0004925632</internalNodes>
          <leafValues>-0.056399938 0.21978356</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.001337697</internalNodes>
          <leafValues>0.05407004 -0.2711037</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.0015087476</internalNodes>
          <leafValues>-0.15641066 0.08555901</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.19586189</internalNodes>
          <leafValues>-0.27050194 0.051232174</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.007863927</internalNodes>
          <leafValues>-0.086929694 0.14177978</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.1582512</internalNodes>
          <leafValues>-0.026783962 0.5689595</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 1.2058335e-05</internalNodes>
          <leafValues>-0.10283995 0.11564744</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.002554716</internalNodes>
          <leafValues>-0.21050565 0.05319597</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.00038044475</internalNodes>
          <leafValues>0.0953283 -0.13960014</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.00037716847</internalNodes>
          <leafValues>0.17297614 -0.07360066</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0041574035</internalNodes>
          <leafValues>-0.26746085 0.046622362</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.020576678</internalNodes>
          <leafValues>0.24637048 -0.04901421</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.003098887</internalNodes>
          <leafValues>-0.2832239 0.047757816</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.083658345</internalNodes>
          <leafValues>0.011650918 -0.83520293</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.01877613</internalNodes>
          <leafValues>-0.033665758 0.3642248</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.0017104807</internalNodes>
          <leafValues>0.078189194 -0.17803726</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.004210663</internalNodes>
          <leafValues>-0.46203735 0.024534414</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 -0.00049788016</internalNodes>
          <leafValues>0.2628576 -0.04591156</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 0.002205737</internalNodes>
          <leafValues>0.038894195 -0.29392162</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.006861255</internalNodes>
          <leafValues>-0.0687938 0.21044117</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.00028368598</internalNodes>
          <leafValues>-0.097822815 0.12584908</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.0006676933</internalNodes>
          <leafValues>0.08052244 -0.21195543</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.003092356</internalNodes>
          <leafValues>-0.2802226 0.037992187</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.059019502</internalNodes>
          <leafValues>-0.028680308 0.3725411</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.46558693</internalNodes>
          <leafValues>0.018647987 -0.64391094</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.17888078</internalNodes>
          <leafValues>-0.038274895 0.34684825</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.00019033674</internalNodes>
          <leafValues>0.15573694 -0.07069407</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.014909435</internalNodes>
          <leafValues>-0.51835376 0.023541132</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.12119976</internalNodes>
          <leafValues>0.68305236 -0.01835578</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.0053121634</internalNodes>
          <leafValues>-0.15111852 0.084402636</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.0006149413</internalNodes>
          <leafValues>0.20033006 -0.058240704</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 -0.10093658</internalNodes>
          <leafValues>0.88180107 -0.012653302</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.003581542</internalNodes>
          <leafValues>0.031119812 -0.40107915</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.0003996879</internalNodes>
          <leafValues>0.23480392 -0.05187568</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 0.002668656</internalNodes>
          <leafValues>0.025501896 -0.4122227</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 -0.0100894235</internalNodes>
          <leafValues>0.2813311 -0.037014373</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 3.8334838e-05</internalNodes>
          <leafValues>-0.07824296 0.14696331</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.05483178</internalNodes>
          <leafValues>0.92365164 -0.010233026</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.08748576</internalNodes>
          <leafValues>0.75102204 -0.009988799</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0027852429</internalNodes>
          <leafValues>-0.23676766 0.05034068</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -8.6462685e-05</internalNodes>
          <leafValues>0.10695594 -0.10882032</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.0021802336</internalNodes>
          <leafValues>-0.17630401 0.059690703</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.08292988</internalNodes>
          <leafValues>0.32629767 -0.031646263</leafValues></_>
        <_>
          <internalNodes>0 -1 1297 -0.0012848664</internalNodes>
          <leafValues>-0.22620504 0.05133575</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0044675046</internalNodes>
          <leafValues>-0.39340046 0.02363725</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 0.0004854999</internalNodes>
          <leafValues>-0.03818495 0.30059582</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 -0.0019010953</internalNodes>
          <leafValues>-0.30180398 0.03643432</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.0014544519</internalNodes>
          <leafValues>0.12641338 -0.087344185</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.012209313</internalNodes>
          <leafValues>-0.022756284 0.4198487</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.017143678</internalNodes>
          <leafValues>-0.082029395 0.11635518</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.0043300623</internalNodes>
          <leafValues>-0.07757506 0.13206223</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.0026200267</internalNodes>
          <leafValues>0.031707462 -0.32102653</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.11628034</internalNodes>
          <leafValues>-0.59762144 0.016975628</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.59710264</internalNodes>
          <leafValues>0.03310387 -0.2943301</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.013552253</internalNodes>
          <leafValues>-0.053540435 0.19288355</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.12929699</internalNodes>
          <leafValues>0.023263033 -0.42960805</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.51018834</internalNodes>
          <leafValues>0.029015196 -0.35641485</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.0006710457</internalNodes>
          <leafValues>0.1301745 -0.08617512</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.013248463</internalNodes>
          <leafValues>0.12003927 -0.09733905</leafValues></_>
        <_>
          <internalNodes>0 -1 950 -0.0018388475</internalNodes>
          <leafValues>-0.21878505 0.061569367</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.057904277</internalNodes>
          <leafValues>-0.030141214 0.35556296</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.00210235</internalNodes>
          <leafValues>0.13072611 -0.10472485</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.013243032</internalNodes>
          <leafValues>-0.05731128 0.20257738</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.002715024</internalNodes>
          <leafValues>-0.24663612 0.041170407</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.0003495022</internalNodes>
          <leafValues>0.21880561 -0.04922565</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0022042114</internalNodes>
          <leafValues>0.027120983 -0.35053247</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.05255016</internalNodes>
          <leafValues>0.38750064 -0.02619877</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.007993868</internalNodes>
          <leafValues>-0.06955664 0.1453</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.03160835</internalNodes>
          <leafValues>-0.062421445 0.1558388</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 0.003922416</internalNodes>
          <leafValues>0.015128716 -0.6748718</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.00066720194</internalNodes>
          <leafValues>-0.03573917 0.29314667</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0057557714</internalNodes>
          <leafValues>0.0136688845 -0.66542786</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.00015858983</internalNodes>
          <leafValues>-0.13800846 0.06510917</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 2.3424014e-05</internalNodes>
          <leafValues>-0.08667378 0.11253571</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.0005648482</internalNodes>
          <leafValues>-0.036237996 0.27652118</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0006217726</internalNodes>
          <leafValues>-0.340603 0.03146523</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.0071322913</internalNodes>
          <leafValues>-0.40961164 0.023640148</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.0012108773</internalNodes>
          <leafValues>-0.06967955 0.1404365</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.002259605</internalNodes>
          <leafValues>-0.108787514 0.08827499</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0943037</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 23 0.017163541</internalNodes>
          <leafValues>-0.100116685 0.2697331</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.04419815</internalNodes>
          <leafValues>0.1764436 -0.16061582</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 0.067515254</internalNodes>
          <leafValues>-0.13497612 0.17047124</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.0050839693</internalNodes>
          <leafValues>-0.20129122 0.08789752</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.007947212</internalNodes>
          <leafValues>-0.2783066 0.09584492</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -3.238147e-05</internalNodes>
          <leafValues>0.0846561 -0.17273979</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 2.5677216e-05</internalNodes>
          <leafValues>-0.10231574 0.14544769</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.0025929236</internalNodes>
          <leafValues>0.07152178 -0.20342393</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.00036735839</internalNodes>
          <leafValues>0.2459517 -0.055445284</leafValues></_>
        <_>
          <internalNodes>0 -1 557 0.23874468</internalNodes>
          <leafValues>-0.032147408 0.53701735</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 0.0019626482</internalNodes>
          <leafValues>0.042184792 -0.32581812</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 0.0041961083</internalNodes>
          <leafValues>0.057921678 -0.23671412</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.0032795863</internalNodes>
          <leafValues>-0.058675114 0.27840823</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.0015122818</internalNodes>
          <leafValues>0.10562548 -0.115421616</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.013027264</internalNodes>
          <leafValues>0.41393557 -0.04145485</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.007809676</internalNodes>
          <leafValues>-0.05281503 0.20526291</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.002220699</internalNodes>
          <leafValues>-0.20376775 0.06345149</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0033051674</internalNodes>
          <leafValues>0.11141826 -0.12900262</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.008412917</internalNodes>
          <leafValues>-0.08986673 0.16565612</leafValues></_>
        <_>
          <internalNodes>0 -1 932 0.0032678694</internalNodes>
          <leafValues>-0.08554624 0.17497388</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0006453395</internalNodes>
          <leafValues>-0.19209893 0.0703059</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.006771148</internalNodes>
          <leafValues>0.027428992 -0.46789226</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.018327251</internalNodes>
          <leafValues>-0.24595886 0.04869561</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.00028020324</internalNodes>
          <leafValues>0.21203254 -0.061542418</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 0.0038894191</internalNodes>
          <leafValues>0.06756542 -0.1998804</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.040940084</internalNodes>
          <leafValues>0.80796134 -0.018981306</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.0010202227</internalNodes>
          <leafValues>-0.06879815 0.14778894</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.013063861</internalNodes>
          <leafValues>0.20484766 -0.06704411</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.00478188</internalNodes>
          <leafValues>-0.07160876 0.15579891</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.006367484</internalNodes>
          <leafValues>0.03570746 -0.3357675</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0021627746</internalNodes>
          <leafValues>-0.35453707 0.031599347</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0025222562</internalNodes>
          <leafValues>0.15652554 -0.07577589</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.12584534</internalNodes>
          <leafValues>-0.05192771 0.24268879</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.025547413</internalNodes>
          <leafValues>-0.20452228 0.05952917</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.05942042</internalNodes>
          <leafValues>0.5427671 -0.018951239</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00036765516</internalNodes>
          <leafValues>-0.06408474 0.18037488</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.00041421212</internalNodes>
          <leafValues>0.1897514 -0.0684549</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.00076293154</internalNodes>
          <leafValues>0.07096191 -0.18842734</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.035309233</internalNodes>
          <leafValues>0.5746169 -0.023262808</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.0018255699</internalNodes>
          <leafValues>0.042235482 -0.3180746</leafValues></_>
        <_>
          <internalNodes>0 -1 357 2.5390891e-05</internalNodes>
          <leafValues>-0.10106094 0.120743096</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 -0.0020190035</internalNodes>
          <leafValues>-0.73219997 0.015713325</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -2.9958195e-05</internalNodes>
          <leafValues>0.11603377 -0.09842989</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.005264903</internalNodes>
          <leafValues>-0.40311038 0.028883593</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.0050734836</internalNodes>
          <leafValues>0.052332442 -0.19696335</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.0005260268</internalNodes>
          <leafValues>0.26810732 -0.042368155</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0032475423</internalNodes>
          <leafValues>-0.29477304 0.039342605</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.005995229</internalNodes>
          <leafValues>0.02933817 -0.35722905</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.030985806</internalNodes>
          <leafValues>-0.024504425 0.4734245</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.0029690708</internalNodes>
          <leafValues>0.0463462 -0.32971197</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.6870727</internalNodes>
          <leafValues>0.028649228 -0.33910078</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.023757242</internalNodes>
          <leafValues>0.13933787 -0.094295986</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.0012706689</internalNodes>
          <leafValues>-0.058518752 0.18021287</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.0137816705</internalNodes>
          <leafValues>-0.5832018 0.019771857</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 -0.00016184892</internalNodes>
          <leafValues>0.1316136 -0.08098962</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.043516487</internalNodes>
          <leafValues>-0.1830763 0.06152495</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -1.0829844e-05</internalNodes>
          <leafValues>0.1279173 -0.08556436</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.016200382</internalNodes>
          <leafValues>0.015615945 -0.67848593</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 0.0029383874</internalNodes>
          <leafValues>0.027496427 -0.33807024</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.07478319</internalNodes>
          <leafValues>-0.20000108 0.04934418</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.2725898</internalNodes>
          <leafValues>-0.52816474 0.018739432</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0048461217</internalNodes>
          <leafValues>0.13884953 -0.07589681</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.0027589113</internalNodes>
          <leafValues>-0.23698598 0.05005641</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.0049032816</internalNodes>
          <leafValues>-0.031652283 0.3742003</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -2.7731836e-05</internalNodes>
          <leafValues>0.05965215 -0.20349653</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 0.0003662571</internalNodes>
          <leafValues>-0.046193946 0.24031346</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.00024760264</internalNodes>
          <leafValues>-0.10965426 0.10416267</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 0.0022724534</internalNodes>
          <leafValues>0.037574604 -0.3049541</leafValues></_>
        <_>
          <internalNodes>0 -1 718 0.01418074</internalNodes>
          <leafValues>-0.06739405 0.15425973</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.017995808</internalNodes>
          <leafValues>-0.110694855 0.097142674</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.03846941</internalNodes>
          <leafValues>0.33589604 -0.042064752</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.0005405415</internalNodes>
          <leafValues>0.2856895 -0.034449536</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0051918924</internalNodes>
          <leafValues>-0.5874936 0.01935228</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.010790644</internalNodes>
          <leafValues>0.017155576 -0.5233256</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.03557495</internalNodes>
          <leafValues>0.3642285 -0.029313898</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.011255518</internalNodes>
          <leafValues>-0.079127766 0.12192014</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.004079932</internalNodes>
          <leafValues>0.23923227 -0.044814795</leafValues></_>
        <_>
          <internalNodes>0 -1 476 2.3918368e-05</internalNodes>
          <leafValues>-0.11755226 0.099081606</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -3.3000433e-05</internalNodes>
          <leafValues>0.06639689 -0.15917549</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.00654786</internalNodes>
          <leafValues>-0.10111607 0.11325484</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.0014204462</internalNodes>
          <leafValues>0.066953726 -0.16377412</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -2.88989e-05</internalNodes>
          <leafValues>0.11416106 -0.09949392</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -2.9442806e-05</internalNodes>
          <leafValues>0.11097599 -0.09680459</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0012567579</internalNodes>
          <leafValues>-0.31773537 0.033103235</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.0022819838</internalNodes>
          <leafValues>0.018195756 -0.4920055</leafValues></_>
        <_>
          <internalNodes>0 -1 600 0.00036555377</internalNodes>
          <leafValues>-0.045993164 0.24212715</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 -0.004158671</internalNodes>
          <leafValues>-0.3837804 0.025269987</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.04456544</internalNodes>
          <leafValues>-0.020721307 0.4782431</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.08058389</internalNodes>
          <leafValues>-0.01808377 0.49566877</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.008167107</internalNodes>
          <leafValues>0.09114386 -0.10925624</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0005695127</internalNodes>
          <leafValues>-0.09249515 0.1122196</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.03950063</internalNodes>
          <leafValues>0.020405749 -0.4519037</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0006162968</internalNodes>
          <leafValues>0.30153695 -0.03441085</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.0014240688</internalNodes>
          <leafValues>0.04838095 -0.201552</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.009415205</internalNodes>
          <leafValues>-0.07937517 0.140911</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.010275734</internalNodes>
          <leafValues>0.15788297 -0.06750282</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.009099408</internalNodes>
          <leafValues>-0.09032847 0.10931313</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 0.0064843707</internalNodes>
          <leafValues>-0.06688415 0.16546388</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.18058835</internalNodes>
          <leafValues>0.53297615 -0.016237771</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.0036043986</internalNodes>
          <leafValues>-0.35818768 0.029550401</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1681203</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 973 -0.008441817</internalNodes>
          <leafValues>0.25784966 -0.12576064</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.012234546</internalNodes>
          <leafValues>0.17237106 -0.13602602</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.010144098</internalNodes>
          <leafValues>-0.106971666 0.20729327</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.016748281</internalNodes>
          <leafValues>0.2217416 -0.12690388</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.18030016</internalNodes>
          <leafValues>0.12266562 -0.20806605</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 -0.0062327096</internalNodes>
          <leafValues>0.19665743 -0.075532734</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.0034610988</internalNodes>
          <leafValues>-0.34118965 0.020571357</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.010774586</internalNodes>
          <leafValues>0.21759935 -0.054758903</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00081715744</internalNodes>
          <leafValues>0.07025574 -0.17257103</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.0090012625</internalNodes>
          <leafValues>-0.009752215 0.49459326</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.0022879886</internalNodes>
          <leafValues>-0.109436005 0.12910797</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.0029774355</internalNodes>
          <leafValues>0.10567109 -0.12168785</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.005860706</internalNodes>
          <leafValues>-0.22814557 0.077508114</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.026685579</internalNodes>
          <leafValues>-0.043519687 0.3098404</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.00042299475</internalNodes>
          <leafValues>0.26013112 -0.0564066</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.05801323</internalNodes>
          <leafValues>-0.051679816 0.2462729</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 0.0034216852</internalNodes>
          <leafValues>0.043597247 -0.33397573</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.023380995</internalNodes>
          <leafValues>0.2296083 -0.055954866</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.0025044414</internalNodes>
          <leafValues>-0.13430424 0.11212076</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -2.8965875e-05</internalNodes>
          <leafValues>0.09497895 -0.12350124</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0025593666</internalNodes>
          <leafValues>-0.26406133 0.04550177</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.00038161076</internalNodes>
          <leafValues>-0.04920244 0.24441116</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.0043152655</internalNodes>
          <leafValues>-0.36230558 0.027333416</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 0.0007656071</internalNodes>
          <leafValues>-0.08391388 0.12259805</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.0014509555</internalNodes>
          <leafValues>0.07504998 -0.13872637</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.014618879</internalNodes>
          <leafValues>-0.09863276 0.15837555</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.020274326</internalNodes>
          <leafValues>0.18482693 -0.06854775</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.15769142</internalNodes>
          <leafValues>0.43644977 -0.02494867</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.0066260407</internalNodes>
          <leafValues>-0.18207058 0.06517697</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 0.00034324493</internalNodes>
          <leafValues>-0.0599639 0.20165448</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.011830175</internalNodes>
          <leafValues>0.023463786 -0.49313113</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.024995644</internalNodes>
          <leafValues>-0.052607518 0.2126684</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.009010466</internalNodes>
          <leafValues>-0.06540618 0.1686154</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.008241108</internalNodes>
          <leafValues>-0.47675934 0.027183248</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.00063009973</internalNodes>
          <leafValues>-0.06684562 0.16837776</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0049642194</internalNodes>
          <leafValues>0.027026579 -0.4410647</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0042553674</internalNodes>
          <leafValues>-0.26147196 0.03937401</leafValues></_>
        <_>
          <internalNodes>0 -1 676 -0.0031370462</internalNodes>
          <leafValues>-0.22859083 0.0473206</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.009456186</internalNodes>
          <leafValues>-0.05187844 0.21679424</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0008937666</internalNodes>
          <leafValues>0.13054495 -0.09782896</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.0026766118</internalNodes>
          <leafValues>0.12783946 -0.0874642</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.0008488466</internalNodes>
          <leafValues>0.08460028 -0.13749643</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 -0.15879107</internalNodes>
          <leafValues>0.9742477 -0.011904058</leafValues></_>
        <_>
          <internalNodes>0 -1 1298 -0.011812601</internalNodes>
          <leafValues>-0.29480073 0.0440414</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.06376389</internalNodes>
          <leafValues>0.4818828 -0.026049636</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.00044973457</internalNodes>
          <leafValues>0.23794001 -0.044475235</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.40016657</internalNodes>
          <leafValues>0.02324408 -0.46479645</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 0.0077033984</internalNodes>
          <leafValues>-0.0814057 0.1353691</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.17595507</internalNodes>
          <leafValues>0.041850857 -0.2567834</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.20883104</internalNodes>
          <leafValues>-0.2905886 0.03537099</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.0031195846</internalNodes>
          <leafValues>0.050141048 -0.21017604</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.16838522</internalNodes>
          <leafValues>0.40472442 -0.02496363</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.17825131</internalNodes>
          <leafValues>0.6872606 -0.015250265</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -2.7675083e-05</internalNodes>
          <leafValues>0.11252416 -0.088827536</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.00029594713</internalNodes>
          <leafValues>0.18549971 -0.057664767</leafValues></_>
        <_>
          <internalNodes>0 -1 920 3.891028e-05</internalNodes>
          <leafValues>-0.08932436 0.116510324</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.00058588746</internalNodes>
          <leafValues>0.08657362 -0.14322999</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.45574373</internalNodes>
          <leafValues>-0.015114986 0.7036094</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.0006406888</internalNodes>
          <leafValues>-0.028825516 0.29732904</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.0011069898</internalNodes>
          <leafValues>-0.26748654 0.038623393</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.00075710483</internalNodes>
          <leafValues>0.1330211 -0.08339503</leafValues></_>
        <_>
          <internalNodes>0 -1 989 0.005430972</internalNodes>
          <leafValues>0.021522703 -0.53852105</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0076338043</internalNodes>
          <leafValues>-0.5669909 0.015508097</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 0.0001878383</internalNodes>
          <leafValues>-0.069252 0.16199632</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.09435637</internalNodes>
          <leafValues>0.45558804 -0.02363895</leafValues></_>
        <_>
          <internalNodes>0 -1 0 0.0010410526</internalNodes>
          <leafValues>0.048072528 -0.21808417</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -3.6007666e-05</internalNodes>
          <leafValues>0.05855944 -0.16066907</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.05617466</internalNodes>
          <leafValues>0.66682297 -0.01650297</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.0019484377</internalNodes>
          <leafValues>-0.052024588 0.19912146</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.007866051</internalNodes>
          <leafValues>0.015469103 -0.7239845</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.00073399325</internalNodes>
          <leafValues>-0.11258529 0.08937803</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.00076440757</internalNodes>
          <leafValues>0.035545863 -0.24442826</leafValues></_>
        <_>
          <internalNodes>0 -1 504 0.0003233907</internalNodes>
          <leafValues>-0.056317594 0.17246817</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.0054048053</internalNodes>
          <leafValues>0.017914513 -0.56717694</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.025341697</internalNodes>
          <leafValues>0.016444338 -0.5059942</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.007442347</internalNodes>
          <leafValues>-0.06063159 0.16015539</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.03408023</internalNodes>
          <leafValues>0.024432976 -0.44148764</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 3.205924e-05</internalNodes>
          <leafValues>-0.10173747 0.09439615</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0002949416</internalNodes>
          <leafValues>-0.051363785 0.18356869</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0017302143</internalNodes>
          <leafValues>-0.4093885 0.02415437</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 -0.04872933</internalNodes>
          <leafValues>0.7150526 -0.014226965</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0011041597</internalNodes>
          <leafValues>-0.056021962 0.15659031</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00025320752</internalNodes>
          <leafValues>0.20384775 -0.055370796</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 0.004482588</internalNodes>
          <leafValues>0.026886495 -0.38857773</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0026894887</internalNodes>
          <leafValues>-0.32859862 0.027237723</leafValues></_>
        <_>
          <internalNodes>0 -1 917 0.0006110706</internalNodes>
          <leafValues>-0.07315648 0.12017301</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.0037036478</internalNodes>
          <leafValues>0.081506 -0.1530977</leafValues></_>
        <_>
          <internalNodes>0 -1 603 0.0037950538</internalNodes>
          <leafValues>-0.06466445 0.15391134</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.0014563196</internalNodes>
          <leafValues>-0.0628349 0.1795825</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.00022646137</internalNodes>
          <leafValues>-0.12344528 0.08476207</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.064011306</internalNodes>
          <leafValues>-0.46498477 0.022468278</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.002995707</internalNodes>
          <leafValues>-0.4388534 0.020428492</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.016216822</internalNodes>
          <leafValues>-0.583955 0.01517938</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.00052171026</internalNodes>
          <leafValues>-0.034581695 0.28472853</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.005278363</internalNodes>
          <leafValues>-0.41500777 0.022701586</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.072013676</internalNodes>
          <leafValues>-0.024445798 0.39887515</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.0022184635</internalNodes>
          <leafValues>-0.11134138 0.084494665</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.007627452</internalNodes>
          <leafValues>-0.056778215 0.17835414</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.06225334</internalNodes>
          <leafValues>0.58524925 -0.017209817</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.62724745</internalNodes>
          <leafValues>0.037629854 -0.27555746</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.128609</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 285 0.005265056</internalNodes>
          <leafValues>-0.08657244 0.28853756</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.0078083985</internalNodes>
          <leafValues>0.17829512 -0.13574286</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.040846985</internalNodes>
          <leafValues>-0.10206523 0.19281651</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0020688297</internalNodes>
          <leafValues>-0.32152647 0.030576816</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.0039977096</internalNodes>
          <leafValues>0.10785662 -0.16597809</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.0020163017</internalNodes>
          <leafValues>0.10457847 -0.15702768</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.0015381165</internalNodes>
          <leafValues>0.07289607 -0.23718597</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0020392118</internalNodes>
          <leafValues>-0.4270774 0.012931316</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0003173172</internalNodes>
          <leafValues>0.25314617 -0.057644803</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 -0.0043189856</internalNodes>
          <leafValues>-0.2825657 0.062344514</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.008106666</internalNodes>
          <leafValues>-0.09342674 0.17982425</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.0027125129</internalNodes>
          <leafValues>0.2118825 -0.045247342</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 -0.0005425445</internalNodes>
          <leafValues>0.22510286 -0.07386073</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.0018347391</internalNodes>
          <leafValues>0.08212004 -0.15523148</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.015951477</internalNodes>
          <leafValues>-0.31870377 0.030160846</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 -0.052645847</internalNodes>
          <leafValues>0.9022199 -0.011677261</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -2.6270469e-05</internalNodes>
          <leafValues>0.107634954 -0.107675985</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 -0.0033210218</internalNodes>
          <leafValues>0.14677295 -0.071129344</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.035732724</internalNodes>
          <leafValues>0.21549483 -0.06767737</leafValues></_>
        <_>
          <internalNodes>0 -1 967 2.0612712e-05</internalNodes>
          <leafValues>-0.08996833 0.12542506</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0028166042</internalNodes>
          <leafValues>0.024798414 -0.41107103</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.07554039</internalNodes>
          <leafValues>0.5177751 -0.021299446</leafValues></_>
        <_>
          <internalNodes>0 -1 707 0.0011625241</internalNodes>
          <leafValues>-0.059646115 0.16990483</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.0015125533</internalNodes>
          <leafValues>-0.061914735 0.16706865</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.005291663</internalNodes>
          <leafValues>-0.16002636 0.06385653</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.0027317214</internalNodes>
          <leafValues>0.06415602 -0.1766869</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 0.09737921</internalNodes>
          <leafValues>0.031822983 -0.34525836</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.17497438</internalNodes>
          <leafValues>-0.019492963 0.57134193</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.001640782</internalNodes>
          <leafValues>0.029997744 -0.37327796</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.0005420047</internalNodes>
          <leafValues>-0.040512912 0.26276517</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.004839072</internalNodes>
          <leafValues>-0.08250573 0.13619357</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.19629249</internalNodes>
          <leafValues>0.02070559 -0.43931425</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.0037730914</internalNodes>
          <leafValues>0.020742863 -0.47346961</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.010371562</internalNodes>
          <leafValues>0.17046477 -0.059056886</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -2.7916936e-05</internalNodes>
          <leafValues>0.11052715 -0.09093574</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.0031501171</internalNodes>
          <leafValues>0.025522979 -0.41763875</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 8.3146544e-05</internalNodes>
          <leafValues>-0.08694254 0.11578813</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 0.11853084</internalNodes>
          <leafValues>-0.023223532 0.4694379</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.004124985</internalNodes>
          <leafValues>0.042005062 -0.26934373</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.00023673972</internalNodes>
          <leafValues>-0.06635503 0.17131834</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0017631457</internalNodes>
          <leafValues>-0.22478183 0.047003116</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.010883224</internalNodes>
          <leafValues>0.120808 -0.081752166</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.0048057456</internalNodes>
          <leafValues>0.0913184 -0.118463926</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0013382973</internalNodes>
          <leafValues>-0.17386945 0.07738873</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.4157049</internalNodes>
          <leafValues>0.015900956 -0.6094287</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.0031322977</internalNodes>
          <leafValues>-0.08006993 0.12093589</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.00036217575</internalNodes>
          <leafValues>-0.046707235 0.20507154</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.15229577</internalNodes>
          <leafValues>-0.014999053 0.64066356</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.0013022728</internalNodes>
          <leafValues>-0.08408053 0.11879543</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.16062336</internalNodes>
          <leafValues>0.3658164 -0.028131543</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.0003408231</internalNodes>
          <leafValues>0.17741238 -0.053175822</leafValues></_>
        <_>
          <internalNodes>0 -1 612 0.005313415</internalNodes>
          <leafValues>0.014678371 -0.6254753</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.023890603</internalNodes>
          <leafValues>0.022597587 -0.42445725</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0061454168</internalNodes>
          <leafValues>-0.26560897 0.036307115</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.0007790968</internalNodes>
          <leafValues>0.0754494 -0.13401802</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.01203418</internalNodes>
          <leafValues>-0.080613725 0.14449488</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.0002655877</internalNodes>
          <leafValues>0.116555825 -0.10118748</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.123999596</internalNodes>
          <leafValues>0.03371387 -0.28332213</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 0.010051848</internalNodes>
          <leafValues>-0.030734913 0.31823495</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.057131656</internalNodes>
          <leafValues>0.71812063 -0.010363311</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.0049106153</internalNodes>
          <leafValues>0.015174909 -0.69846886</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00043968594</internalNodes>
          <leafValues>0.19801301 -0.047590915</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.0030849057</internalNodes>
          <leafValues>0.035374407 -0.27697974</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.006411493</internalNodes>
          <leafValues>-0.07447069 0.13426648</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.008463147</internalNodes>
          <leafValues>0.022638539 -0.43940893</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.028246691</internalNodes>
          <leafValues>0.023160513 -0.42746234</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.086569056</internalNodes>
          <leafValues>0.38894355 -0.026551995</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.004790796</internalNodes>
          <leafValues>-0.07242096 0.14318821</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.0063443035</internalNodes>
          <leafValues>0.012648426 -0.57788634</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.030302523</internalNodes>
          <leafValues>0.21384916 -0.0440474</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.005955434</internalNodes>
          <leafValues>0.1354575 -0.06861857</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 0.0005601841</internalNodes>
          <leafValues>-0.04311452 0.2433616</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 0.002664682</internalNodes>
          <leafValues>0.032132138 -0.31298164</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.008866728</internalNodes>
          <leafValues>0.010778435 -0.7234325</leafValues></_>
        <_>
          <internalNodes>0 -1 937 0.012274476</internalNodes>
          <leafValues>0.023550166 -0.40146485</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -5.4218377e-05</internalNodes>
          <leafValues>0.10637254 -0.100445576</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.0019937558</internalNodes>
          <leafValues>-0.32344577 0.033731833</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 -0.0002118675</internalNodes>
          <leafValues>0.14821683 -0.07049797</leafValues></_>
        <_>
          <internalNodes>0 -1 968 0.0034038497</internalNodes>
          <leafValues>0.014666317 -0.5998876</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.0019309897</internalNodes>
          <leafValues>0.17674926 -0.053836156</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.003188964</internalNodes>
          <leafValues>0.09863263 -0.09899017</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.074905664</internalNodes>
          <leafValues>-0.034369566 0.29164988</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.0024013561</internalNodes>
          <leafValues>-0.25396207 0.03583636</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.68610376</internalNodes>
          <leafValues>0.7490089 -0.013528762</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0004927588</internalNodes>
          <leafValues>-0.034069702 0.24517725</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.002259629</internalNodes>
          <leafValues>-0.49558902 0.02100009</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.0055024573</internalNodes>
          <leafValues>0.15193434 -0.06538175</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.021111073</internalNodes>
          <leafValues>0.47496 -0.020774528</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.05458747</internalNodes>
          <leafValues>-0.4790958 0.02273743</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 0.015885677</internalNodes>
          <leafValues>-0.06519218 0.14399923</leafValues></_>
        <_>
          <internalNodes>0 -1 976 0.30752784</internalNodes>
          <leafValues>0.03102228 -0.332736</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0031908955</internalNodes>
          <leafValues>-0.25576103 0.039895874</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 0.00051806215</internalNodes>
          <leafValues>-0.03525545 0.25352472</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 0.0063649705</internalNodes>
          <leafValues>0.02554152 -0.34550136</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.025195515</internalNodes>
          <leafValues>0.2250165 -0.039126143</leafValues></_>
        <_>
          <internalNodes>0 -1 671 0.070132285</internalNodes>
          <leafValues>-0.019854216 0.4602417</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.003178515</internalNodes>
          <leafValues>0.23354761 -0.04146396</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.050631426</internalNodes>
          <leafValues>-0.21131258 0.0476592</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.0027693175</internalNodes>
          <leafValues>-0.41054285 0.022321085</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.0007709936</internalNodes>
          <leafValues>-0.12886351 0.07850486</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0375463</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 620 0.028386727</internalNodes>
          <leafValues>-0.079398684 0.3191812</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.03843031</internalNodes>
          <leafValues>0.09103437 -0.24226631</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -2.8600713e-05</internalNodes>
          <leafValues>0.11757093 -0.17043404</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.010241555</internalNodes>
          <leafValues>-0.12811144 0.13790451</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.15086931</internalNodes>
          <leafValues>-0.07601231 0.24278326</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.008637985</internalNodes>
          <leafValues>-0.057433583 0.30099925</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0049832854</internalNodes>
          <leafValues>-0.11108757 0.13711818</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.039833</internalNodes>
          <leafValues>0.38779953 -0.062896505</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -0.0011741325</internalNodes>
          <leafValues>-0.22152504 0.104313366</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.0016033729</internalNodes>
          <leafValues>0.049072117 -0.19826804</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.17882133</internalNodes>
          <leafValues>0.0653188 -0.37610495</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.0002866411</internalNodes>
          <leafValues>-0.07769818 0.18111469</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0019078748</internalNodes>
          <leafValues>-0.19688827 0.06956836</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.004638047</internalNodes>
          <leafValues>-0.4620058 0.005633755</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.00380628</internalNodes>
          <leafValues>0.11383434 -0.10025312</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.040368497</internalNodes>
          <leafValues>0.42459378 -0.03539296</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.00055448746</internalNodes>
          <leafValues>0.07052676 -0.15717556</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.00692571</internalNodes>
          <leafValues>-0.08179548 0.15944172</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.049292773</internalNodes>
          <leafValues>0.1920486 -0.060740963</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.12010828</internalNodes>
          <leafValues>-0.01920495 0.51024604</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.00018353242</internalNodes>
          <leafValues>-0.07633944 0.1548872</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.001967486</internalNodes>
          <leafValues>-0.27668926 0.04199545</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.0045854384</internalNodes>
          <leafValues>-0.094854526 0.116591014</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -2.5246765e-05</internalNodes>
          <leafValues>0.121240556 -0.09167257</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0039697266</internalNodes>
          <leafValues>-0.075723335 0.13675688</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.018974151</internalNodes>
          <leafValues>0.22251017 -0.05607381</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.0029461314</internalNodes>
          <leafValues>-0.1793133 0.06030689</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.0005860199</internalNodes>
          <leafValues>0.06307352 -0.19720902</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 0.00049921277</internalNodes>
          <leafValues>-0.09515428 0.11899018</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.0011030782</internalNodes>
          <leafValues>-0.1504829 0.07313717</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.0005101819</internalNodes>
          <leafValues>-0.04807225 0.22633937</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -9.0696645e-05</internalNodes>
          <leafValues>0.106784515 -0.10807382</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.0039045</internalNodes>
          <leafValues>0.03604025 -0.26592347</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.011987943</internalNodes>
          <leafValues>0.046901412 -0.20810314</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 -0.0028739586</internalNodes>
          <leafValues>-0.274104 0.03385714</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 0.0002894919</internalNodes>
          <leafValues>-0.05054948 0.1856986</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -6.277348e-05</internalNodes>
          <leafValues>0.078366816 -0.12173834</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.0006165841</internalNodes>
          <leafValues>-0.033701245 0.26348573</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.5097457</internalNodes>
          <leafValues>-0.016371476 0.5883551</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.008610101</internalNodes>
          <leafValues>-0.05318578 0.16336599</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.04693625</internalNodes>
          <leafValues>0.4975436 -0.022651048</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.004783295</internalNodes>
          <leafValues>0.030346477 -0.36730087</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.01455198</internalNodes>
          <leafValues>-0.6874302 0.013638838</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.06282148</internalNodes>
          <leafValues>0.0069366344 -0.92002547</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.026754105</internalNodes>
          <leafValues>0.20280181 -0.047553368</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.0009001461</internalNodes>
          <leafValues>-0.13051872 0.106113404</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.080709875</internalNodes>
          <leafValues>0.4663758 -0.021805253</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.0043995995</internalNodes>
          <leafValues>-0.13301198 0.07529468</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.0010153521</internalNodes>
          <leafValues>-0.066092946 0.1512844</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.06552747</internalNodes>
          <leafValues>0.056586392 -0.15326755</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.238001</internalNodes>
          <leafValues>-0.10238501 0.091862455</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.0019061535</internalNodes>
          <leafValues>0.12534505 -0.105146185</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.008422205</internalNodes>
          <leafValues>-0.36563948 0.027861407</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.08064003</internalNodes>
          <leafValues>-0.017959185 0.5510877</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.00028301217</internalNodes>
          <leafValues>0.095021956 -0.10361102</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.0011117567</internalNodes>
          <leafValues>-0.09006804 0.10436016</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.28136483</internalNodes>
          <leafValues>0.8304148 -0.0104204</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.001451023</internalNodes>
          <leafValues>0.07715007 -0.12441809</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 -0.005171337</internalNodes>
          <leafValues>0.23042056 -0.04025273</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.0041293614</internalNodes>
          <leafValues>0.14923854 -0.068533495</leafValues></_>
        <_>
          <internalNodes>0 -1 829 0.01819459</internalNodes>
          <leafValues>0.01791936 -0.61438555</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.15590858</internalNodes>
          <leafValues>-0.018775728 0.53346443</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 0.0028786801</internalNodes>
          <leafValues>0.014564426 -0.7606512</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.026132569</internalNodes>
          <leafValues>0.3023783 -0.03361063</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.017819047</internalNodes>
          <leafValues>0.040700074 -0.24899203</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.0007474978</internalNodes>
          <leafValues>-0.030921597 0.29829338</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.006218602</internalNodes>
          <leafValues>-0.3783718 0.024424508</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.011605535</internalNodes>
          <leafValues>0.15909883 -0.06472713</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.006118922</internalNodes>
          <leafValues>0.14839323 -0.06297808</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0013691075</internalNodes>
          <leafValues>0.039550878 -0.24580728</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.0004988708</internalNodes>
          <leafValues>-0.040065054 0.23505223</leafValues></_>
        <_>
          <internalNodes>0 -1 479 0.005212824</internalNodes>
          <leafValues>0.020226032 -0.49880227</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.003911597</internalNodes>
          <leafValues>-0.39336252 0.021925496</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0002960876</internalNodes>
          <leafValues>0.20329878 -0.049569223</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.024834296</internalNodes>
          <leafValues>-0.5694254 0.017453367</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 2.7733335e-05</internalNodes>
          <leafValues>-0.07714901 0.12160764</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -8.117822e-05</internalNodes>
          <leafValues>0.064568534 -0.14065735</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 -0.0032130522</internalNodes>
          <leafValues>-0.18514594 0.057018068</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.0009751641</internalNodes>
          <leafValues>0.03825574 -0.23006691</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.0003913999</internalNodes>
          <leafValues>-0.062538564 0.15819156</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.006469016</internalNodes>
          <leafValues>0.22447696 -0.047778785</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 0.0034704623</internalNodes>
          <leafValues>0.028143046 -0.34659564</leafValues></_>
        <_>
          <internalNodes>0 -1 971 -0.0014800308</internalNodes>
          <leafValues>0.13623042 -0.08512648</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.017046344</internalNodes>
          <leafValues>-0.083504565 0.11295885</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.007498647</internalNodes>
          <leafValues>0.13008142 -0.08126422</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.0044107176</internalNodes>
          <leafValues>-0.3928689 0.025842031</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.00052762823</internalNodes>
          <leafValues>0.2818592 -0.035517745</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.0041828346</internalNodes>
          <leafValues>-0.5920886 0.017731883</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.007843064</internalNodes>
          <leafValues>-0.05104215 0.1756951</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.005255621</internalNodes>
          <leafValues>0.049278166 -0.18623708</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.03659165</internalNodes>
          <leafValues>-0.026457824 0.3781401</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.038114585</internalNodes>
          <leafValues>0.62437314 -0.013384943</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00591817</internalNodes>
          <leafValues>-0.080814116 0.103968196</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.00089416676</internalNodes>
          <leafValues>0.07249715 -0.11759489</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.17588845</internalNodes>
          <leafValues>-0.013354423 0.65560347</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.4206095</internalNodes>
          <leafValues>0.7948735 -0.009022867</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.018153898</internalNodes>
          <leafValues>0.3942561 -0.021377245</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 0.006501371</internalNodes>
          <leafValues>0.015550849 -0.5762046</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.011578567</internalNodes>
          <leafValues>-0.047395613 0.17676209</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.008277543</internalNodes>
          <leafValues>-0.517005 0.017353559</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0558485</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 716 -0.025317632</internalNodes>
          <leafValues>0.10702915 -0.2026957</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.0171923</internalNodes>
          <leafValues>0.18130936 -0.10653154</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 0.011314644</internalNodes>
          <leafValues>-0.13158873 0.12187023</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.045680217</internalNodes>
          <leafValues>0.3702523 -0.011769108</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.006189822</internalNodes>
          <leafValues>-0.12615792 0.15166298</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.0017230669</internalNodes>
          <leafValues>0.10429241 -0.14242299</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.00010722695</internalNodes>
          <leafValues>-0.14960194 0.06982702</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.0040531727</internalNodes>
          <leafValues>-0.06750201 0.15878405</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.0013353121</internalNodes>
          <leafValues>-0.13125417 0.094160005</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.014079854</internalNodes>
          <leafValues>0.16807322 -0.07666635</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.010282004</internalNodes>
          <leafValues>0.17334832 -0.084470734</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 0.0016649636</internalNodes>
          <leafValues>0.07284367 -0.23334254</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.010080831</internalNodes>
          <leafValues>-0.07760459 0.15615973</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 2.9268904e-05</internalNodes>
          <leafValues>-0.11007562 0.11426874</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.009303194</internalNodes>
          <leafValues>-0.057045016 0.28101832</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.004067878</internalNodes>
          <leafValues>0.060088437 -0.2831051</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.007868232</internalNodes>
          <leafValues>-0.06109672 0.24662398</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.00035870654</internalNodes>
          <leafValues>-0.04352274 0.22573538</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.0009761929</internalNodes>
          <leafValues>0.055446107 -0.19429848</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.004334869</internalNodes>
          <leafValues>0.06152446 -0.19261093</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.011347912</internalNodes>
          <leafValues>-0.026516015 0.44565716</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0029031667</internalNodes>
          <leafValues>-0.19949487 0.054024164</leafValues></_>
        <_>
          <internalNodes>0 -1 463 0.068361126</internalNodes>
          <leafValues>-0.02148785 0.4366584</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.031320482</internalNodes>
          <leafValues>-0.20832635 0.05517904</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 -0.0029262076</internalNodes>
          <leafValues>-0.6232619 0.0103966715</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 0.0003886986</internalNodes>
          <leafValues>-0.044456873 0.22425847</leafValues></_>
        <_>
          <internalNodes>0 -1 1302 -0.0051992293</internalNodes>
          <leafValues>-0.31114718 0.034399763</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -2.7920167e-05</internalNodes>
          <leafValues>0.1348377 -0.07419664</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.025781896</internalNodes>
          <leafValues>0.199134 -0.051273067</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.014601624</internalNodes>
          <leafValues>-0.42020777 0.029051485</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 -0.053361103</internalNodes>
          <leafValues>0.50831145 -0.022037754</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.008885603</internalNodes>
          <leafValues>-0.22359604 0.049290694</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0006995356</internalNodes>
          <leafValues>0.06143888 -0.20213017</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.002989131</internalNodes>
          <leafValues>-0.03562501 0.3073241</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.0028491258</internalNodes>
          <leafValues>-0.24786331 0.039498426</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.00020025576</internalNodes>
          <leafValues>-0.07231968 0.14233457</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.00048875733</internalNodes>
          <leafValues>-0.044421714 0.22301503</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.009326359</internalNodes>
          <leafValues>-0.17838106 0.051093925</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.05752085</internalNodes>
          <leafValues>0.052130427 -0.1682223</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.0049410583</internalNodes>
          <leafValues>0.13661698 -0.07345331</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.03859578</internalNodes>
          <leafValues>0.30782992 -0.033892244</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.019355811</internalNodes>
          <leafValues>-0.1007953 0.09964569</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.008504625</internalNodes>
          <leafValues>0.1916846 -0.0545003</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.0037794681</internalNodes>
          <leafValues>-0.22690989 0.041744042</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0017967152</internalNodes>
          <leafValues>0.109318174 -0.094892494</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.002645213</internalNodes>
          <leafValues>0.11965651 -0.085200146</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 0.0029939562</internalNodes>
          <leafValues>-0.08566811 0.11946455</leafValues></_>
        <_>
          <internalNodes>0 -1 550 3.0695548e-05</internalNodes>
          <leafValues>-0.09899256 0.09781945</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 0.0005359944</internalNodes>
          <leafValues>-0.046330415 0.20381474</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.0019093445</internalNodes>
          <leafValues>0.04658514 -0.20009476</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.00032379993</internalNodes>
          <leafValues>0.051114835 -0.16763118</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.0005591633</internalNodes>
          <leafValues>-0.033575192 0.287345</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.0015123234</internalNodes>
          <leafValues>-0.24724475 0.03637486</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.0075844177</internalNodes>
          <leafValues>-0.05800847 0.15564775</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.0029989942</internalNodes>
          <leafValues>-0.36765927 0.023946159</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.017994436</internalNodes>
          <leafValues>0.061695673 -0.15985969</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.00029440245</internalNodes>
          <leafValues>-0.044433404 0.19759588</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0021684167</internalNodes>
          <leafValues>-0.104772724 0.08973673</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.0002845579</internalNodes>
          <leafValues>0.06318154 -0.17565748</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.013839162</internalNodes>
          <leafValues>-0.07119645 0.13210312</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.0019255594</internalNodes>
          <leafValues>-0.04855151 0.25739175</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.100514546</internalNodes>
          <leafValues>0.024240332 -0.42347878</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.0011146872</internalNodes>
          <leafValues>-0.09275954 0.11043861</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.0039705583</internalNodes>
          <leafValues>-0.37846687 0.023075463</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.027534306</internalNodes>
          <leafValues>-0.02022014 0.44585928</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.06610662</internalNodes>
          <leafValues>-0.656235 0.015606667</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.015773766</internalNodes>
          <leafValues>-0.065700606 0.14838043</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.0016806818</internalNodes>
          <leafValues>0.037259456 -0.28038868</leafValues></_>
        <_>
          <internalNodes>0 -1 618 0.09621262</internalNodes>
          <leafValues>-0.017162617 0.7231702</leafValues></_>
        <_>
          <internalNodes>0 -1 873 0.0006159486</internalNodes>
          <leafValues>-0.035785682 0.24230932</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0028157593</internalNodes>
          <leafValues>-0.55629367 0.01852478</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.022586327</internalNodes>
          <leafValues>0.1737297 -0.05366823</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.01760443</internalNodes>
          <leafValues>-0.069317974 0.13667047</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0026649397</internalNodes>
          <leafValues>-0.40652883 0.022082489</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.00049436314</internalNodes>
          <leafValues>-0.039459474 0.24762715</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 0.001722906</internalNodes>
          <leafValues>0.020589156 -0.49047115</leafValues></_>
        <_>
          <internalNodes>0 -1 548 2.9497223e-05</internalNodes>
          <leafValues>-0.08744519 0.10393914</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.008682179</internalNodes>
          <leafValues>0.018056614 -0.43518648</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 -0.0021034589</internalNodes>
          <leafValues>-0.2270739 0.037798226</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.009816054</internalNodes>
          <leafValues>0.17860886 -0.050039187</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.046129655</internalNodes>
          <leafValues>-0.021390526 0.4485266</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.017226234</internalNodes>
          <leafValues>0.014538557 -0.6539627</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.059186667</internalNodes>
          <leafValues>0.6688045 -0.014113273</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -2.845562e-05</internalNodes>
          <leafValues>0.11006879 -0.07739978</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0008176897</internalNodes>
          <leafValues>-0.22623244 0.04131577</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0004790331</internalNodes>
          <leafValues>0.20362496 -0.043299053</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0038468018</internalNodes>
          <leafValues>-0.45923483 0.020654218</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00020654059</internalNodes>
          <leafValues>-0.053953752 0.15048431</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.0013681783</internalNodes>
          <leafValues>-0.21287476 0.040296666</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.009464827</internalNodes>
          <leafValues>-0.34825656 0.021228466</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 1.2058335e-05</internalNodes>
          <leafValues>-0.09117665 0.09105904</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -3.479382e-05</internalNodes>
          <leafValues>0.12195944 -0.06878667</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.008437958</internalNodes>
          <leafValues>0.035876658 -0.23794605</leafValues></_>
        <_>
          <internalNodes>0 -1 669 0.16315693</internalNodes>
          <leafValues>-0.01478016 0.60629046</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.045179486</internalNodes>
          <leafValues>-0.51418304 0.018922161</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.04850384</internalNodes>
          <leafValues>-0.026756065 0.33657405</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.0013543367</internalNodes>
          <leafValues>-0.07895775 0.109015584</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.0003870137</internalNodes>
          <leafValues>-0.080755726 0.10877429</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.0044552814</internalNodes>
          <leafValues>0.04135167 -0.21748517</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.009357817</internalNodes>
          <leafValues>-0.057647098 0.15890962</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1430275</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 161 -0.022828605</internalNodes>
          <leafValues>0.20849934 -0.11415525</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.029735997</internalNodes>
          <leafValues>-0.09046861 0.23618816</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.0043748515</internalNodes>
          <leafValues>0.10434625 -0.14779449</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.007442614</internalNodes>
          <leafValues>-0.071224764 0.3643265</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.2748248</internalNodes>
          <leafValues>-0.5266537 0.013250459</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.0017011573</internalNodes>
          <leafValues>0.15287648 -0.09306922</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.0046064807</internalNodes>
          <leafValues>0.03914729 -0.21067148</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.0056391223</internalNodes>
          <leafValues>-0.09804648 0.1240989</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 3.1721458e-05</internalNodes>
          <leafValues>-0.11494739 0.11424873</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.0019890293</internalNodes>
          <leafValues>-0.084403545 0.1668917</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.0049681785</internalNodes>
          <leafValues>-0.09537344 0.122785434</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.0006159186</internalNodes>
          <leafValues>0.094991736 -0.11586685</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.00369451</internalNodes>
          <leafValues>-0.19243069 0.05944132</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.023571158</internalNodes>
          <leafValues>-0.022961896 0.34161988</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.00047415262</internalNodes>
          <leafValues>-0.04689519 0.23205002</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.0045795487</internalNodes>
          <leafValues>-0.22029842 0.045653377</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.00047279726</internalNodes>
          <leafValues>0.24088529 -0.040940676</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.0060007656</internalNodes>
          <leafValues>0.02528972 -0.38793972</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.003219763</internalNodes>
          <leafValues>-0.05943579 0.19586025</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.009720916</internalNodes>
          <leafValues>0.41929016 -0.019530468</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 0.0028392787</internalNodes>
          <leafValues>0.04052073 -0.26375732</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.023568343</internalNodes>
          <leafValues>0.60775626 -0.018633464</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.0024662614</internalNodes>
          <leafValues>-0.09345028 0.10333265</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.02002073</internalNodes>
          <leafValues>-0.5576671 0.016316492</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.0050982507</internalNodes>
          <leafValues>-0.06317208 0.15948735</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.032434672</internalNodes>
          <leafValues>-0.031649537 0.33345878</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0038405391</internalNodes>
          <leafValues>-0.05367027 0.16634026</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.001595825</internalNodes>
          <leafValues>-0.18339698 0.05364182</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.31315356</internalNodes>
          <leafValues>-0.023513142 0.46340242</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -8.7283945e-05</internalNodes>
          <leafValues>0.0773219 -0.12705585</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.026376456</internalNodes>
          <leafValues>-0.0309437 0.31288415</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.19984096</internalNodes>
          <leafValues>0.009879064 -0.9511427</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 -0.0028270145</internalNodes>
          <leafValues>-0.35173678 0.023470137</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.0031579114</internalNodes>
          <leafValues>0.032989107 -0.2844567</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 -0.0004446463</internalNodes>
          <leafValues>0.2204468 -0.050838754</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.08766523</internalNodes>
          <leafValues>-0.020303912 0.43060508</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.0060016536</internalNodes>
          <leafValues>-0.050755586 0.20566872</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.0019168614</internalNodes>
          <leafValues>0.014242794 -0.5534504</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.003730666</internalNodes>
          <leafValues>-0.068431325 0.13475299</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.0071122292</internalNodes>
          <leafValues>0.016200546 -0.47472858</leafValues></_>
        <_>
          <internalNodes>0 -1 361 3.1083648e-05</internalNodes>
          <leafValues>-0.083621256 0.11015706</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.0017553958</internalNodes>
          <leafValues>0.0705687 -0.124190025</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.038272068</internalNodes>
          <leafValues>0.5267449 -0.02343347</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.039052833</internalNodes>
          <leafValues>0.48320398 -0.016529143</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0051158564</internalNodes>
          <leafValues>-0.17405815 0.04962932</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.000233174</internalNodes>
          <leafValues>0.1715607 -0.05136759</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.32365608</internalNodes>
          <leafValues>-0.01796578 0.5002751</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.104165226</internalNodes>
          <leafValues>0.054329574 -0.17450964</leafValues></_>
        <_>
          <internalNodes>0 -1 542 3.2639105e-05</internalNodes>
          <leafValues>-0.07439844 0.11630658</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.002064139</internalNodes>
          <leafValues>0.12002589 -0.07286679</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.032609466</internalNodes>
          <leafValues>-0.0860389 0.119043306</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.010084433</internalNodes>
          <leafValues>0.07123405 -0.13561074</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.0019195804</internalNodes>
          <leafValues>-0.22221307 0.038629074</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 0.0034471303</internalNodes>
          <leafValues>-0.06037568 0.1404788</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.020419804</internalNodes>
          <leafValues>0.2061742 -0.049398407</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.00083290203</internalNodes>
          <leafValues>-0.25339076 0.036051266</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -3.251824e-05</internalNodes>
          <leafValues>0.13747776 -0.07230067</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 3.489936e-05</internalNodes>
          <leafValues>-0.079892255 0.11016007</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 0.0020257123</internalNodes>
          <leafValues>0.025081968 -0.4003567</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.0004904807</internalNodes>
          <leafValues>-0.043339893 0.23596768</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0037349984</internalNodes>
          <leafValues>-0.27039063 0.036428135</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 0.00089917576</internalNodes>
          <leafValues>-0.07071399 0.13326305</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.0065899817</internalNodes>
          <leafValues>-0.7196051 0.01065925</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.002849405</internalNodes>
          <leafValues>0.15110692 -0.056314513</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.5645401</internalNodes>
          <leafValues>0.75317913 -0.010256755</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.000738346</internalNodes>
          <leafValues>-0.11413205 0.07605106</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.017016796</internalNodes>
          <leafValues>0.16574357 -0.055307344</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.01760349</internalNodes>
          <leafValues>-0.03074553 0.2964128</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.0004700757</internalNodes>
          <leafValues>0.07243409 -0.15677533</leafValues></_>
        <_>
          <internalNodes>0 -1 949 8.40695e-05</internalNodes>
          <leafValues>-0.081817925 0.108937964</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.010448508</internalNodes>
          <leafValues>-0.044775575 0.20002775</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.07731524</internalNodes>
          <leafValues>0.33525586 -0.025428504</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.010622332</internalNodes>
          <leafValues>0.016554018 -0.57363427</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.0008037343</internalNodes>
          <leafValues>-0.18732294 0.04325261</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 0.00013434366</internalNodes>
          <leafValues>-0.06841022 0.12562293</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.0010182213</internalNodes>
          <leafValues>-0.04929305 0.16544648</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.0039429795</internalNodes>
          <leafValues>-0.42222303 0.021353403</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 0.0018148742</internalNodes>
          <leafValues>0.03379062 -0.23594664</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.0005623997</internalNodes>
          <leafValues>-0.0339481 0.24100035</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.012031961</internalNodes>
          <leafValues>-0.65571994 0.013217274</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.02137205</internalNodes>
          <leafValues>0.4179309 -0.02025266</leafValues></_>
        <_>
          <internalNodes>0 -1 934 0.010944849</internalNodes>
          <leafValues>0.018986283 -0.46514198</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.00022306695</internalNodes>
          <leafValues>0.1665217 -0.053787205</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0041420287</internalNodes>
          <leafValues>0.10936277 -0.084401265</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.013352527</internalNodes>
          <leafValues>-0.2014869 0.041771192</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.08254557</internalNodes>
          <leafValues>0.022815976 -0.3810262</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.001289764</internalNodes>
          <leafValues>-0.23745807 0.032519087</leafValues></_>
        <_>
          <internalNodes>0 -1 747 -0.031122385</internalNodes>
          <leafValues>0.16652483 -0.050344102</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.0011568689</internalNodes>
          <leafValues>-0.19703665 0.04423609</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 -0.02938914</internalNodes>
          <leafValues>0.8566352 -0.00949146</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.021677602</internalNodes>
          <leafValues>0.17074363 -0.04992385</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.00018135295</internalNodes>
          <leafValues>-0.096981235 0.09469889</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.01506131</internalNodes>
          <leafValues>0.1413146 -0.058583062</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.0009746577</internalNodes>
          <leafValues>0.06882435 -0.13217583</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.004467285</internalNodes>
          <leafValues>-0.35208976 0.02408369</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.020148858</internalNodes>
          <leafValues>0.6883321 -0.014532346</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.0030904873</internalNodes>
          <leafValues>-0.27233702 0.033366874</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.0005466215</internalNodes>
          <leafValues>0.23315677 -0.04037469</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.4824034</internalNodes>
          <leafValues>-0.010843072 0.7653411</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.00047416735</internalNodes>
          <leafValues>-0.033819586 0.23948516</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects><_>0 0 1 4 -1.</_><_>0 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 6 -1.</_><_>0 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 6 -1.</_><_>0 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 9 -1.</_><_>0 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 8 -1.</_><_>0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 16 -1.</_><_>0 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 24 -1.</_><_>0 12 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 1 -1.</_><_>2 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 2 -1.</_><_>2 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 4 -1.</_><_>0 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 2 -1.</_><_>2 0 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 3 -1.</_><_>2 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 6 -1.</_><_>0 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 3 -1.</_><_>2 0 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 22 -1.</_><_>0 11 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 1 -1.</_><_>3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 4 -1.</_><_>0 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 8 -1.</_><_>0 0 3 4 2.</_><_>3 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 1 -1.</_><_>4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 6 -1.</_><_>0 0 4 3 2.</_><_>4 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 13 -1.</_><_>6 0 6 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 16 -1.</_><_>6 0 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 14 1 -1.</_><_>7 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 14 4 -1.</_><_>0 0 7 2 2.</_><_>7 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 14 7 -1.</_><_>7 0 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 7 24 -1.</_><_>0 8 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 8 -1.</_><_>8 0 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 10 -1.</_><_>8 0 8 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 17 -1.</_><_>8 0 8 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 18 1 -1.</_><_>9 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 18 3 -1.</_><_>9 0 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 1 -1.</_><_>10 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 18 -1.</_><_>0 0 10 9 2.</_><_>10 9 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 20 24 -1.</_><_>0 0 10 12 2.</_><_>10 12 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 4 -1.</_><_>0 0 11 2 2.</_><_>11 2 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 3 -1.</_><_>11 0 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 22 -1.</_><_>0 0 11 11 2.</_><_>11 11 11 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 1 -1.</_><_>12 0 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 2 -1.</_><_>12 0 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 21 -1.</_><_>0 7 12 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 18 -1.</_><_>0 0 12 9 2.</_><_>12 9 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 15 10 -1.</_><_>0 5 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 17 12 -1.</_><_>0 6 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 17 24 -1.</_><_>0 8 17 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 22 18 -1.</_><_>0 6 22 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 2 -1.</_><_>0 1 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 21 -1.</_><_>0 7 24 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>0 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 4 -1.</_><_>0 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 2 3 -1.</_><_>1 1 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 6 -1.</_><_>0 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 18 -1.</_><_>0 10 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 22 -1.</_><_>0 12 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 2 4 -1.</_><_>0 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 2 6 -1.</_><_>0 3 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 3 -1.</_><_>2 1 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 16 -1.</_><_>0 1 2 8 2.</_><_>2 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 3 8 -1.</_><_>0 5 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 8 16 -1.</_><_>0 1 4 8 2.</_><_>4 9 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 10 17 -1.</_><_>5 1 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 12 10 -1.</_><_>6 1 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 21 11 -1.</_><_>7 1 7 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 16 6 -1.</_><_>0 1 8 3 2.</_><_>8 4 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 10 -1.</_><_>8 1 8 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 8 22 -1.</_><_>0 12 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 14 -1.</_><_>8 1 8 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 23 -1.</_><_>8 1 8 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 20 10 -1.</_><_>10 1 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 20 -1.</_><_>0 1 12 10 2.</_><_>12 11 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 22 -1.</_><_>0 1 12 11 2.</_><_>12 12 12 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 13 6 -1.</_><_>0 3 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 1 2 -1.</_><_>0 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 4 -1.</_><_>1 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 1 22 -1.</_><_>0 13 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 6 -1.</_><_>0 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 12 -1.</_><_>0 2 2 6 2.</_><_>2 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 6 -1.</_><_>0 4 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 8 14 -1.</_><_>4 2 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 10 17 -1.</_><_>5 2 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 12 17 -1.</_><_>6 2 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 16 6 -1.</_><_>0 2 8 3 2.</_><_>8 5 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 8 12 -1.</_><_>0 6 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 22 20 -1.</_><_>0 2 11 10 2.</_><_>11 12 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 22 -1.</_><_>0 13 24 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 1 10 -1.</_><_>0 8 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 11 -1.</_><_>1 3 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 15 -1.</_><_>1 3 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 3 2 -1.</_><_>0 4 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 6 10 -1.</_><_>0 3 3 5 2.</_><_>3 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 2 -1.</_><_>8 3 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 22 20 -1.</_><_>0 3 11 10 2.</_><_>11 13 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 13 -1.</_><_>1 4 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 4 -1.</_><_>0 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 11 -1.</_><_>3 4 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 9 16 -1.</_><_>3 4 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 21 19 -1.</_><_>7 4 7 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 12 -1.</_><_>1 5 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 5 15 -1.</_><_>0 10 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 14 -1.</_><_>0 5 6 7 2.</_><_>6 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 9 -1.</_><_>12 5 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 19 -1.</_><_>12 5 12 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 1 -1.</_><_>1 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 2 -1.</_><_>0 6 1 1 2.</_><_>1 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 1 4 -1.</_><_>0 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 1 8 -1.</_><_>0 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 3 3 -1.</_><_>0 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 8 3 -1.</_><_>4 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 12 1 -1.</_><_>6 6 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 12 14 -1.</_><_>0 13 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 14 3 -1.</_><_>0 7 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 1 15 -1.</_><_>0 12 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 3 17 -1.</_><_>1 7 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 6 7 -1.</_><_>2 7 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 12 7 -1.</_><_>4 7 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 12 9 -1.</_><_>4 7 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 10 8 -1.</_><_>0 7 5 4 2.</_><_>5 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 12 12 -1.</_><_>0 7 6 6 2.</_><_>6 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 22 6 -1.</_><_>0 7 11 3 2.</_><_>11 10 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 2 2 -1.</_><_>0 8 1 1 2.</_><_>1 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 5 -1.</_><_>2 8 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 7 -1.</_><_>2 8 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 9 -1.</_><_>2 8 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 18 10 -1.</_><_>0 8 9 5 2.</_><_>9 13 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 16 14 -1.</_><_>0 15 16 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 21 3 -1.</_><_>0 9 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 9 6 -1.</_><_>3 9 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 12 4 -1.</_><_>4 9 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 2 -1.</_><_>12 9 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 3 -1.</_><_>12 9 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 24 4 -1.</_><_>12 9 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 2 4 -1.</_><_>0 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 9 10 -1.</_><_>3 10 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 1 6 -1.</_><_>0 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 6 4 -1.</_><_>2 11 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 9 5 -1.</_><_>3 11 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 8 6 -1.</_><_>4 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 2 4 -1.</_><_>1 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 9 6 -1.</_><_>3 12 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 12 2 -1.</_><_>4 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 10 7 -1.</_><_>5 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 12 -1.</_><_>0 12 12 6 2.</_><_>12 18 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 3 1 -1.</_><_>1 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 1 9 -1.</_><_>0 16 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 9 9 -1.</_><_>3 13 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 8 2 -1.</_><_>4 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 8 3 -1.</_><_>4 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 14 5 -1.</_><_>7 13 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 24 5 -1.</_><_>8 13 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 24 7 -1.</_><_>8 13 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 24 10 -1.</_><_>0 13 12 5 2.</_><_>12 18 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 1 -1.</_><_>1 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 2 -1.</_><_>1 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 1 6 -1.</_><_>0 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 6 -1.</_><_>0 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 4 6 -1.</_><_>0 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 24 8 -1.</_><_>0 14 12 4 2.</_><_>12 18 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 2 6 -1.</_><_>0 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 9 3 -1.</_><_>3 15 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 10 4 -1.</_><_>5 15 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 1 8 -1.</_><_>0 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 2 8 -1.</_><_>0 20 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 14 8 -1.</_><_>0 16 7 4 2.</_><_>7 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 18 2 -1.</_><_>0 16 9 1 2.</_><_>9 17 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 17 3 -1.</_><_>0 17 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 1 6 -1.</_><_>0 19 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 16 1 -1.</_><_>8 17 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 24 2 -1.</_><_>8 17 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 4 -1.</_><_>0 20 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 6 -1.</_><_>0 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 6 -1.</_><_>0 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 9 2 -1.</_><_>3 18 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 9 5 -1.</_><_>3 18 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 22 4 -1.</_><_>0 20 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 2 -1.</_><_>0 19 1 1 2.</_><_>1 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 2 -1.</_><_>1 19 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 6 4 -1.</_><_>2 19 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 1 4 -1.</_><_>0 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 4 1 -1.</_><_>2 20 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 2 4 -1.</_><_>0 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 6 3 -1.</_><_>2 20 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 3 4 -1.</_><_>0 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 24 4 -1.</_><_>12 20 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 2 1 -1.</_><_>1 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 2 3 -1.</_><_>1 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 1 -1.</_><_>2 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 6 1 -1.</_><_>2 21 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 3 -1.</_><_>2 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 8 3 -1.</_><_>4 21 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 2 2 -1.</_><_>0 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 4 2 -1.</_><_>2 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 2 -1.</_><_>2 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 1 -1.</_><_>3 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 3 2 -1.</_><_>0 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 4 2 -1.</_><_>0 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 8 2 -1.</_><_>4 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 2 1 -1.</_><_>1 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 4 1 -1.</_><_>2 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 6 1 -1.</_><_>3 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 23 24 1 -1.</_><_>12 23 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 1 2 -1.</_><_>1 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 3 1 -1.</_><_>2 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 2 2 -1.</_><_>1 0 1 1 2.</_><_>2 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 4 1 -1.</_><_>3 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 2 2 -1.</_><_>1 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 4 2 -1.</_><_>3 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 6 2 -1.</_><_>3 0 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 6 1 -1.</_><_>4 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 3 2 -1.</_><_>1 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 4 4 -1.</_><_>1 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 8 4 -1.</_><_>1 0 4 2 2.</_><_>5 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 10 6 -1.</_><_>1 0 5 3 2.</_><_>6 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 16 1 -1.</_><_>9 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 16 3 -1.</_><_>9 0 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 18 6 -1.</_><_>1 3 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 19 12 -1.</_><_>1 4 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 22 24 -1.</_><_>1 12 22 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 8 12 -1.</_><_>1 1 4 6 2.</_><_>5 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 12 22 -1.</_><_>5 1 4 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 10 8 -1.</_><_>1 1 5 4 2.</_><_>6 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 18 9 -1.</_><_>7 1 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 10 8 -1.</_><_>1 5 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 20 6 -1.</_><_>11 1 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 2 4 -1.</_><_>1 2 1 2 2.</_><_>2 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 3 22 -1.</_><_>2 2 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 8 10 -1.</_><_>1 2 4 5 2.</_><_>5 7 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 2 1 -1.</_><_>2 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 3 11 -1.</_><_>2 3 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 6 10 -1.</_><_>4 3 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 8 6 -1.</_><_>1 3 4 3 2.</_><_>5 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 6 15 -1.</_><_>3 4 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 21 4 -1.</_><_>8 4 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 3 8 -1.</_><_>2 5 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 3 11 -1.</_><_>2 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 6 15 -1.</_><_>3 5 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 6 6 -1.</_><_>1 5 3 3 2.</_><_>4 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 2 2 -1.</_><_>1 6 1 1 2.</_><_>2 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 6 3 -1.</_><_>3 6 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 6 15 -1.</_><_>3 6 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 3 15 -1.</_><_>1 11 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 18 16 -1.</_><_>10 6 9 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 20 18 -1.</_><_>1 12 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 22 4 -1.</_><_>1 7 11 2 2.</_><_>12 9 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 3 3 -1.</_><_>2 8 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 6 7 -1.</_><_>4 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 12 8 -1.</_><_>1 8 6 4 2.</_><_>7 12 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 11 3 -1.</_><_>1 9 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 6 12 -1.</_><_>1 9 3 6 2.</_><_>4 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 22 14 -1.</_><_>1 9 11 7 2.</_><_>12 16 11 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 2 10 -1.</_><_>1 10 1 5 2.</_><_>2 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 9 12 -1.</_><_>4 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 3 1 -1.</_><_>2 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 9 9 -1.</_><_>4 11 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 16 3 -1.</_><_>1 12 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 6 10 -1.</_><_>1 12 3 5 2.</_><_>4 17 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 12 6 -1.</_><_>1 12 6 3 2.</_><_>7 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 3 1 -1.</_><_>2 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 9 9 -1.</_><_>4 13 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 3 1 -1.</_><_>2 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 12 6 -1.</_><_>5 14 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 15 1 -1.</_><_>6 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 21 10 -1.</_><_>8 14 7 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 20 3 -1.</_><_>1 15 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 6 2 -1.</_><_>3 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 8 2 -1.</_><_>5 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 10 3 -1.</_><_>6 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 9 5 -1.</_><_>4 16 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 8 1 -1.</_><_>5 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 9 5 -1.</_><_>4 17 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 12 1 -1.</_><_>5 17 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 10 6 -1.</_><_>1 17 5 3 2.</_><_>6 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 18 21 1 -1.</_><_>8 18 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 18 21 6 -1.</_><_>1 20 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 2 2 -1.</_><_>1 20 1 1 2.</_><_>2 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 6 3 -1.</_><_>3 20 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 15 1 -1.</_><_>6 20 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 4 3 -1.</_><_>3 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 14 3 -1.</_><_>8 21 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 18 2 -1.</_><_>1 22 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 4 2 -1.</_><_>3 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 6 2 -1.</_><_>4 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 18 2 -1.</_><_>1 23 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 23 4 1 -1.</_><_>3 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 23 10 1 -1.</_><_>6 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 3 8 -1.</_><_>3 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 2 2 -1.</_><_>2 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 6 -1.</_><_>2 0 2 3 2.</_><_>4 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 8 8 -1.</_><_>2 0 4 4 2.</_><_>6 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 12 -1.</_><_>2 6 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 21 21 -1.</_><_>9 0 7 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 20 1 -1.</_><_>12 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 20 20 -1.</_><_>12 0 10 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 22 1 -1.</_><_>13 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 22 18 -1.</_><_>2 0 11 9 2.</_><_>13 9 11 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 22 6 -1.</_><_>2 3 22 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 22 9 -1.</_><_>2 3 22 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 2 2 -1.</_><_>2 1 1 1 2.</_><_>3 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 6 4 -1.</_><_>2 1 3 2 2.</_><_>5 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 10 4 -1.</_><_>2 1 5 2 2.</_><_>7 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 10 8 -1.</_><_>2 1 5 4 2.</_><_>7 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 2 6 -1.</_><_>2 2 1 3 2.</_><_>3 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 3 8 -1.</_><_>3 2 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 3 20 -1.</_><_>3 2 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 4 10 -1.</_><_>2 2 2 5 2.</_><_>4 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 4 -1.</_><_>2 2 3 2 2.</_><_>5 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 12 -1.</_><_>2 2 3 6 2.</_><_>5 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 19 22 -1.</_><_>2 13 19 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 2 2 -1.</_><_>2 3 1 1 2.</_><_>3 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 22 16 -1.</_><_>13 3 11 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 18 12 -1.</_><_>2 7 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 2 6 -1.</_><_>2 4 1 3 2.</_><_>3 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 16 20 -1.</_><_>10 4 8 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 20 18 -1.</_><_>12 4 10 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 4 21 6 -1.</_><_>2 6 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 2 2 -1.</_><_>2 5 1 1 2.</_><_>3 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 8 10 -1.</_><_>2 5 4 5 2.</_><_>6 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 9 18 -1.</_><_>2 11 9 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 22 5 -1.</_><_>13 5 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 22 3 -1.</_><_>2 6 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 2 2 -1.</_><_>2 6 1 1 2.</_><_>3 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 3 18 -1.</_><_>3 6 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 10 6 -1.</_><_>2 6 5 3 2.</_><_>7 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 7 9 -1.</_><_>2 9 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 9 7 -1.</_><_>5 7 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 9 8 -1.</_><_>5 7 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 12 8 -1.</_><_>6 7 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 18 16 -1.</_><_>8 7 6 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 7 14 -1.</_><_>2 14 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 10 15 -1.</_><_>2 12 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 22 9 -1.</_><_>13 7 11 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 15 15 -1.</_><_>7 8 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 2 2 -1.</_><_>3 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 2 11 -1.</_><_>3 9 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 3 6 -1.</_><_>2 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 9 4 -1.</_><_>5 9 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 9 14 -1.</_><_>5 9 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 15 15 -1.</_><_>7 9 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 14 2 -1.</_><_>2 11 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 20 3 -1.</_><_>2 12 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 4 1 -1.</_><_>4 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 6 10 -1.</_><_>2 12 3 5 2.</_><_>5 17 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 4 12 -1.</_><_>2 16 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 20 12 -1.</_><_>2 18 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 9 2 -1.</_><_>5 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 3 8 -1.</_><_>2 17 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 12 3 -1.</_><_>6 13 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 6 2 -1.</_><_>2 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 16 2 2 -1.</_><_>2 16 1 1 2.</_><_>3 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 18 3 -1.</_><_>8 17 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 21 3 -1.</_><_>2 18 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 8 3 -1.</_><_>6 18 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 12 6 -1.</_><_>6 18 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 18 2 -1.</_><_>8 18 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 18 6 -1.</_><_>2 20 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 20 6 -1.</_><_>2 20 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 19 3 1 -1.</_><_>3 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 19 15 2 -1.</_><_>7 19 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 19 21 2 -1.</_><_>9 19 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 1 2 -1.</_><_>2 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 2 2 -1.</_><_>2 20 1 1 2.</_><_>3 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 18 2 -1.</_><_>2 21 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 21 2 1 -1.</_><_>3 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 21 2 2 -1.</_><_>2 21 1 1 2.</_><_>3 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 1 2 -1.</_><_>2 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 6 1 -1.</_><_>4 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 23 22 1 -1.</_><_>13 23 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 2 16 -1.</_><_>3 0 1 8 2.</_><_>4 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 2 4 -1.</_><_>3 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 6 1 -1.</_><_>6 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 8 12 -1.</_><_>3 0 4 6 2.</_><_>7 6 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 15 4 -1.</_><_>8 0 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 6 -1.</_><_>9 0 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 21 19 -1.</_><_>10 0 7 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 1 -1.</_><_>12 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 20 20 -1.</_><_>3 0 10 10 2.</_><_>13 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 16 24 -1.</_><_>3 12 16 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 17 3 -1.</_><_>3 1 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 3 23 -1.</_><_>4 1 1 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 19 9 -1.</_><_>3 4 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 6 8 -1.</_><_>3 2 3 4 2.</_><_>6 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 8 4 -1.</_><_>3 2 4 2 2.</_><_>7 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 8 8 -1.</_><_>3 2 4 4 2.</_><_>7 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 5 6 -1.</_><_>3 4 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 10 6 -1.</_><_>3 2 5 3 2.</_><_>8 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 14 6 -1.</_><_>3 4 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 2 2 -1.</_><_>3 3 1 1 2.</_><_>4 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 1 4 -1.</_><_>3 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 6 12 -1.</_><_>5 4 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 3 12 -1.</_><_>3 8 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 6 20 -1.</_><_>3 4 3 10 2.</_><_>6 14 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 4 18 -1.</_><_>3 10 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 6 6 -1.</_><_>3 6 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 16 6 -1.</_><_>3 6 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 6 16 -1.</_><_>3 5 3 8 2.</_><_>6 13 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 4 15 -1.</_><_>3 10 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 5 6 -1.</_><_>3 7 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 15 3 -1.</_><_>8 5 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 12 8 -1.</_><_>3 5 6 4 2.</_><_>9 9 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 2 2 -1.</_><_>3 6 1 1 2.</_><_>4 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 8 6 -1.</_><_>3 6 4 3 2.</_><_>7 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 18 2 -1.</_><_>9 6 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 16 18 -1.</_><_>3 15 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 19 16 -1.</_><_>3 14 19 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 18 6 -1.</_><_>9 7 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 16 14 -1.</_><_>3 14 16 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 9 13 -1.</_><_>6 8 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 15 3 -1.</_><_>8 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 18 2 -1.</_><_>3 8 9 1 2.</_><_>12 9 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 2 2 -1.</_><_>3 9 1 1 2.</_><_>4 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 9 2 6 -1.</_><_>3 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 3 7 -1.</_><_>4 11 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 12 4 -1.</_><_>3 11 6 2 2.</_><_>9 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 4 10 -1.</_><_>3 12 2 5 2.</_><_>5 17 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 12 5 -1.</_><_>7 12 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 12 10 -1.</_><_>7 12 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 12 8 -1.</_><_>3 13 6 4 2.</_><_>9 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 12 8 -1.</_><_>7 14 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 21 3 -1.</_><_>10 14 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 11 3 -1.</_><_>3 16 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 17 3 -1.</_><_>3 16 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 3 1 -1.</_><_>4 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 16 2 2 -1.</_><_>3 16 1 1 2.</_><_>4 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 2 2 -1.</_><_>3 17 1 1 2.</_><_>4 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 15 4 -1.</_><_>8 17 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 17 19 3 -1.</_><_>3 18 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 2 1 -1.</_><_>4 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 2 2 -1.</_><_>3 18 1 1 2.</_><_>4 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 6 3 -1.</_><_>5 18 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 4 3 -1.</_><_>3 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 16 2 -1.</_><_>3 18 8 1 2.</_><_>11 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 9 5 -1.</_><_>6 19 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 2 2 -1.</_><_>3 20 1 1 2.</_><_>4 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 2 2 -1.</_><_>3 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 20 2 4 -1.</_><_>3 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 21 6 3 -1.</_><_>3 22 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 22 4 2 -1.</_><_>5 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 23 4 1 -1.</_><_>5 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 2 1 -1.</_><_>5 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 2 2 -1.</_><_>4 0 1 1 2.</_><_>5 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 4 10 -1.</_><_>4 0 2 5 2.</_><_>6 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 2 24 -1.</_><_>4 8 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 6 3 -1.</_><_>7 0 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 5 15 -1.</_><_>4 5 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 12 1 -1.</_><_>10 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 18 6 -1.</_><_>4 2 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 20 24 -1.</_><_>4 12 20 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 2 2 -1.</_><_>4 1 1 1 2.</_><_>5 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 3 23 -1.</_><_>5 1 1 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 18 6 -1.</_><_>4 3 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 9 5 -1.</_><_>7 2 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 6 10 -1.</_><_>4 2 3 5 2.</_><_>7 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 15 2 -1.</_><_>9 2 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 10 4 -1.</_><_>4 2 5 2 2.</_><_>9 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 16 6 -1.</_><_>4 4 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 20 22 -1.</_><_>4 13 20 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 18 10 -1.</_><_>4 8 18 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 2 2 -1.</_><_>4 4 1 1 2.</_><_>5 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 3 3 -1.</_><_>4 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 4 12 -1.</_><_>4 9 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 5 6 -1.</_><_>4 7 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 1 15 -1.</_><_>4 11 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 12 1 -1.</_><_>8 6 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 15 8 -1.</_><_>9 6 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 3 3 -1.</_><_>4 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 9 9 -1.</_><_>7 8 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 15 3 -1.</_><_>4 10 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 3 4 -1.</_><_>4 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 12 1 -1.</_><_>8 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 11 8 3 -1.</_><_>8 11 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 1 4 -1.</_><_>4 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 6 8 -1.</_><_>4 12 3 4 2.</_><_>7 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 18 12 -1.</_><_>4 12 9 6 2.</_><_>13 18 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 15 1 -1.</_><_>9 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 1 2 -1.</_><_>4 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 15 1 -1.</_><_>9 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 15 7 -1.</_><_>9 14 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 15 9 -1.</_><_>4 17 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 2 1 -1.</_><_>5 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 8 3 -1.</_><_>4 17 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 2 2 -1.</_><_>4 17 1 1 2.</_><_>5 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 3 6 -1.</_><_>5 17 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 13 6 -1.</_><_>4 19 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 12 6 -1.</_><_>8 18 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 18 5 6 -1.</_><_>4 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 19 2 2 -1.</_><_>4 19 1 1 2.</_><_>5 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 19 15 1 -1.</_><_>9 19 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 6 2 -1.</_><_>4 21 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 14 4 -1.</_><_>4 22 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 21 2 2 -1.</_><_>4 21 1 1 2.</_><_>5 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 1 2 -1.</_><_>4 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 2 2 -1.</_><_>4 22 1 1 2.</_><_>5 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 6 2 -1.</_><_>6 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 3 2 -1.</_><_>4 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 22 17 2 -1.</_><_>4 23 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 2 2 -1.</_><_>5 0 1 1 2.</_><_>6 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 3 21 -1.</_><_>6 0 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 16 1 -1.</_><_>13 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 8 24 -1.</_><_>5 8 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 18 1 -1.</_><_>14 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 9 24 -1.</_><_>5 12 9 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 12 6 -1.</_><_>5 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 12 9 -1.</_><_>5 3 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 13 4 -1.</_><_>5 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 9 -1.</_><_>5 3 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 19 24 -1.</_><_>5 12 19 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 3 1 -1.</_><_>6 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 2 2 -1.</_><_>5 1 1 1 2.</_><_>6 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 1 6 -1.</_><_>5 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 6 16 -1.</_><_>7 1 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 6 15 -1.</_><_>5 6 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 12 9 -1.</_><_>5 4 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 16 6 -1.</_><_>5 4 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 2 1 -1.</_><_>6 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 2 2 -1.</_><_>5 2 1 1 2.</_><_>6 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 1 12 -1.</_><_>5 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 4 22 -1.</_><_>5 2 2 11 2.</_><_>7 13 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 6 12 -1.</_><_>5 2 3 6 2.</_><_>8 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 14 9 -1.</_><_>5 5 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 14 12 -1.</_><_>5 6 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 5 3 -1.</_><_>5 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 3 10 12 -1.</_><_>5 3 5 6 2.</_><_>10 9 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 3 14 -1.</_><_>6 4 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 14 20 -1.</_><_>5 14 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 2 2 -1.</_><_>5 5 1 1 2.</_><_>6 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 18 15 -1.</_><_>11 6 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 19 16 -1.</_><_>5 14 19 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 9 12 -1.</_><_>5 12 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 8 10 -1.</_><_>5 9 4 5 2.</_><_>9 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 15 4 -1.</_><_>10 9 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 6 3 -1.</_><_>5 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 8 3 -1.</_><_>5 10 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 1 6 -1.</_><_>5 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 1 12 -1.</_><_>5 17 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 8 2 -1.</_><_>5 12 4 1 2.</_><_>9 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 6 4 -1.</_><_>5 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 11 3 -1.</_><_>5 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 3 10 -1.</_><_>6 13 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 2 4 -1.</_><_>5 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 6 8 -1.</_><_>5 13 3 4 2.</_><_>8 17 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 7 3 -1.</_><_>5 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 7 3 -1.</_><_>5 17 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 15 2 -1.</_><_>10 18 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 15 6 -1.</_><_>5 20 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 1 2 -1.</_><_>5 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 2 2 -1.</_><_>5 19 1 1 2.</_><_>6 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 5 4 -1.</_><_>5 21 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 15 2 -1.</_><_>10 19 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 18 2 -1.</_><_>11 20 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 16 4 -1.</_><_>5 22 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 21 1 2 -1.</_><_>5 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 21 2 2 -1.</_><_>5 21 1 1 2.</_><_>6 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 1 2 -1.</_><_>5 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 23 4 1 -1.</_><_>7 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 23 9 1 -1.</_><_>8 23 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 1 2 -1.</_><_>6 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 16 20 -1.</_><_>6 0 8 10 2.</_><_>14 10 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 10 6 -1.</_><_>6 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 6 -1.</_><_>6 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 10 -1.</_><_>6 5 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 8 -1.</_><_>6 4 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 18 24 -1.</_><_>6 8 18 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 2 15 -1.</_><_>6 6 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 14 21 -1.</_><_>13 1 7 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 9 15 -1.</_><_>6 6 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 11 6 -1.</_><_>6 3 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 2 2 -1.</_><_>7 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 1 15 -1.</_><_>6 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 4 13 -1.</_><_>8 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 11 12 -1.</_><_>6 6 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 12 12 -1.</_><_>6 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 3 6 -1.</_><_>7 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 3 10 6 -1.</_><_>6 5 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 13 20 -1.</_><_>6 14 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 16 3 -1.</_><_>14 6 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 14 16 -1.</_><_>6 14 14 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 12 6 -1.</_><_>10 7 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 7 18 3 -1.</_><_>15 7 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 2 10 -1.</_><_>6 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 4 4 -1.</_><_>6 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 18 6 -1.</_><_>6 8 9 3 2.</_><_>15 11 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 14 8 -1.</_><_>6 9 7 4 2.</_><_>13 13 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 9 2 -1.</_><_>6 10 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 1 2 -1.</_><_>6 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 3 9 -1.</_><_>7 10 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 2 4 -1.</_><_>6 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 9 12 -1.</_><_>9 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 9 14 -1.</_><_>9 10 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 10 2 -1.</_><_>11 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 2 2 -1.</_><_>6 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 8 2 -1.</_><_>6 12 4 1 2.</_><_>10 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 5 3 -1.</_><_>6 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 10 4 -1.</_><_>6 13 5 2 2.</_><_>11 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 5 2 -1.</_><_>6 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 13 9 -1.</_><_>6 17 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 16 3 -1.</_><_>6 15 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 6 3 -1.</_><_>6 16 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 11 8 -1.</_><_>6 19 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 14 9 -1.</_><_>6 18 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 12 8 -1.</_><_>10 16 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 5 4 -1.</_><_>6 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 12 6 -1.</_><_>6 19 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 2 2 -1.</_><_>6 18 1 1 2.</_><_>7 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 2 2 -1.</_><_>7 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 3 3 -1.</_><_>6 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 10 6 -1.</_><_>6 20 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 13 6 -1.</_><_>6 20 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 19 2 2 -1.</_><_>6 19 1 1 2.</_><_>7 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 2 2 -1.</_><_>6 20 1 1 2.</_><_>7 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 9 1 -1.</_><_>9 20 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 8 2 -1.</_><_>6 21 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 6 2 -1.</_><_>8 21 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 3 2 -1.</_><_>6 22 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 2 3 -1.</_><_>8 0 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 6 2 -1.</_><_>7 0 3 1 2.</_><_>10 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 7 6 -1.</_><_>7 2 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 8 6 -1.</_><_>7 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 9 3 -1.</_><_>7 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 14 9 -1.</_><_>7 3 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 8 13 -1.</_><_>11 1 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 7 6 -1.</_><_>7 4 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 7 9 -1.</_><_>7 4 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 11 6 -1.</_><_>7 3 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 11 9 -1.</_><_>7 4 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 8 18 -1.</_><_>11 2 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 12 12 -1.</_><_>7 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 17 12 -1.</_><_>7 6 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 14 20 -1.</_><_>14 4 7 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 15 6 -1.</_><_>12 5 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 8 18 -1.</_><_>11 6 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 1 6 -1.</_><_>7 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 10 4 -1.</_><_>7 7 5 2 2.</_><_>12 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 15 13 -1.</_><_>12 7 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 2 8 -1.</_><_>7 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 6 2 -1.</_><_>7 8 3 1 2.</_><_>10 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 10 12 -1.</_><_>7 8 5 6 2.</_><_>12 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 10 6 -1.</_><_>7 10 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 4 4 -1.</_><_>7 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 1 4 -1.</_><_>7 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 3 4 -1.</_><_>7 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 15 2 -1.</_><_>12 11 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 7 12 -1.</_><_>7 15 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 1 4 -1.</_><_>7 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 10 12 -1.</_><_>7 16 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 3 4 -1.</_><_>7 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 6 9 -1.</_><_>7 16 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 14 3 -1.</_><_>7 15 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 10 9 -1.</_><_>7 18 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 16 4 -1.</_><_>7 17 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 4 2 -1.</_><_>7 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 20 14 3 -1.</_><_>7 21 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 2 2 -1.</_><_>7 21 1 1 2.</_><_>8 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 4 1 -1.</_><_>9 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 8 2 -1.</_><_>7 22 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 6 2 -1.</_><_>9 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 23 6 1 -1.</_><_>9 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 2 2 -1.</_><_>8 0 1 1 2.</_><_>9 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 12 14 -1.</_><_>12 0 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 12 4 -1.</_><_>14 0 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 6 -1.</_><_>8 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 10 8 -1.</_><_>8 4 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 11 2 -1.</_><_>8 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 11 3 -1.</_><_>8 1 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 16 6 -1.</_><_>8 2 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 16 9 -1.</_><_>8 3 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 6 1 -1.</_><_>10 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 9 4 -1.</_><_>11 1 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 9 8 -1.</_><_>8 5 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 7 6 -1.</_><_>8 4 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 9 6 -1.</_><_>8 4 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 3 3 -1.</_><_>8 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 8 20 -1.</_><_>12 4 4 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 4 6 16 -1.</_><_>8 12 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 14 5 -1.</_><_>15 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 12 5 -1.</_><_>12 6 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 7 18 -1.</_><_>8 12 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 1 2 -1.</_><_>8 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 3 4 -1.</_><_>8 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 2 6 -1.</_><_>8 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 4 -1.</_><_>8 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 8 4 -1.</_><_>12 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 7 2 -1.</_><_>8 10 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 8 2 -1.</_><_>8 10 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 1 4 -1.</_><_>8 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 6 -1.</_><_>8 10 2 3 2.</_><_>10 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 3 8 -1.</_><_>8 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 9 10 -1.</_><_>11 10 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 5 3 -1.</_><_>8 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 7 12 -1.</_><_>8 14 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 2 -1.</_><_>10 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 6 4 -1.</_><_>8 11 3 2 2.</_><_>11 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 6 -1.</_><_>8 13 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 8 3 -1.</_><_>8 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 1 4 -1.</_><_>8 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 4 6 -1.</_><_>8 12 2 3 2.</_><_>10 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 3 6 -1.</_><_>8 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 4 4 -1.</_><_>8 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 13 6 -1.</_><_>8 15 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 3 8 -1.</_><_>9 13 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 2 4 -1.</_><_>8 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 4 2 -1.</_><_>8 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 4 4 -1.</_><_>8 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 12 9 -1.</_><_>12 14 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 12 4 -1.</_><_>12 16 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 6 6 -1.</_><_>8 18 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 2 2 -1.</_><_>8 18 1 1 2.</_><_>9 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 10 4 -1.</_><_>8 20 5 2 2.</_><_>13 22 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 13 4 -1.</_><_>8 22 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 4 3 -1.</_><_>10 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 9 3 -1.</_><_>8 22 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 21 12 3 -1.</_><_>8 22 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 6 2 -1.</_><_>10 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 23 6 1 -1.</_><_>10 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 8 -1.</_><_>9 0 2 4 2.</_><_>11 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 12 7 -1.</_><_>13 0 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 1 -1.</_><_>14 0 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 20 -1.</_><_>14 0 5 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 14 4 -1.</_><_>16 0 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 14 6 -1.</_><_>16 0 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 8 24 -1.</_><_>9 8 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 6 -1.</_><_>9 2 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 2 15 -1.</_><_>9 6 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 8 21 -1.</_><_>13 1 4 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 5 8 -1.</_><_>9 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 6 3 -1.</_><_>11 2 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 12 9 -1.</_><_>9 5 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 4 12 -1.</_><_>9 3 2 6 2.</_><_>11 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 12 4 -1.</_><_>9 4 6 2 2.</_><_>15 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 14 10 -1.</_><_>9 4 7 5 2.</_><_>16 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 4 2 -1.</_><_>9 5 2 1 2.</_><_>11 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 6 16 -1.</_><_>11 5 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 6 -1.</_><_>9 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 4 4 -1.</_><_>9 8 2 2 2.</_><_>11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 15 -1.</_><_>9 13 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 3 4 -1.</_><_>9 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 3 12 -1.</_><_>9 12 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 12 3 -1.</_><_>13 8 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 12 14 -1.</_><_>13 8 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 6 2 -1.</_><_>9 9 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 15 14 -1.</_><_>9 15 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 4 4 -1.</_><_>9 9 2 2 2.</_><_>11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 10 -1.</_><_>11 9 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 3 4 -1.</_><_>9 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 15 13 -1.</_><_>14 9 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 1 2 -1.</_><_>9 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 3 4 -1.</_><_>9 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 3 6 -1.</_><_>9 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 6 8 -1.</_><_>9 10 3 4 2.</_><_>12 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 4 6 -1.</_><_>9 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 12 14 -1.</_><_>13 10 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 2 4 -1.</_><_>9 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 4 8 -1.</_><_>9 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 11 3 -1.</_><_>9 12 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 1 4 -1.</_><_>9 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 1 4 -1.</_><_>9 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 3 4 -1.</_><_>9 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 7 9 -1.</_><_>9 17 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 10 3 -1.</_><_>9 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 2 2 -1.</_><_>9 15 1 1 2.</_><_>10 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 15 15 1 -1.</_><_>14 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 3 6 -1.</_><_>9 20 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 5 6 -1.</_><_>9 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 7 6 -1.</_><_>9 21 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 8 6 -1.</_><_>9 20 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 9 6 -1.</_><_>9 20 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 4 4 -1.</_><_>9 20 2 2 2.</_><_>11 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 13 3 -1.</_><_>9 22 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 23 6 1 -1.</_><_>11 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 4 -1.</_><_>10 0 2 2 2.</_><_>12 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 7 12 -1.</_><_>10 4 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 9 6 -1.</_><_>10 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 10 3 -1.</_><_>10 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 14 6 -1.</_><_>10 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 3 21 -1.</_><_>11 1 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 8 12 -1.</_><_>10 1 4 6 2.</_><_>14 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 2 -1.</_><_>10 1 6 1 2.</_><_>16 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 6 -1.</_><_>10 1 6 3 2.</_><_>16 4 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 8 -1.</_><_>10 1 6 4 2.</_><_>16 5 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 3 22 -1.</_><_>11 2 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 6 2 -1.</_><_>10 2 3 1 2.</_><_>13 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 8 -1.</_><_>10 2 6 4 2.</_><_>16 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 1 15 -1.</_><_>10 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 4 20 -1.</_><_>10 14 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 1 15 -1.</_><_>10 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 2 12 -1.</_><_>10 5 1 6 2.</_><_>11 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 3 6 -1.</_><_>10 7 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 1 4 -1.</_><_>10 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 1 6 -1.</_><_>10 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 5 4 -1.</_><_>10 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 5 12 -1.</_><_>10 10 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 2 4 -1.</_><_>10 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 1 6 -1.</_><_>10 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 4 2 -1.</_><_>10 8 2 1 2.</_><_>12 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 5 2 -1.</_><_>10 9 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 5 12 -1.</_><_>10 12 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 12 6 -1.</_><_>10 11 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 14 3 -1.</_><_>10 9 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 1 2 -1.</_><_>10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 2 -1.</_><_>10 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 6 -1.</_><_>10 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 4 4 -1.</_><_>10 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 5 6 -1.</_><_>10 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 4 -1.</_><_>10 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 12 -1.</_><_>10 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 8 -1.</_><_>10 10 2 4 2.</_><_>12 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 3 2 -1.</_><_>10 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 14 6 -1.</_><_>10 10 7 3 2.</_><_>17 13 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 1 9 -1.</_><_>10 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 4 -1.</_><_>10 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 6 -1.</_><_>10 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 6 -1.</_><_>10 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 5 6 -1.</_><_>10 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 2 4 -1.</_><_>10 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 3 6 -1.</_><_>10 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 1 4 -1.</_><_>10 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 2 -1.</_><_>10 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 5 3 -1.</_><_>10 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 3 4 -1.</_><_>10 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 5 6 -1.</_><_>10 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 17 6 4 -1.</_><_>10 19 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 1 4 -1.</_><_>10 20 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 3 4 -1.</_><_>10 20 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 5 6 -1.</_><_>10 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 13 3 -1.</_><_>10 19 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 9 4 -1.</_><_>10 22 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 2 2 -1.</_><_>10 21 1 1 2.</_><_>11 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 13 3 -1.</_><_>10 22 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 22 5 2 -1.</_><_>10 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 2 10 -1.</_><_>11 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 3 24 -1.</_><_>11 8 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 5 6 -1.</_><_>11 3 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 2 6 -1.</_><_>11 5 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 2 18 -1.</_><_>11 9 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 10 5 -1.</_><_>16 3 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 4 12 -1.</_><_>11 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 3 6 -1.</_><_>12 5 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 3 4 -1.</_><_>12 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 4 -1.</_><_>11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 4 4 -1.</_><_>11 6 2 2 2.</_><_>13 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 6 2 -1.</_><_>14 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 12 3 -1.</_><_>17 6 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 9 17 -1.</_><_>14 7 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 1 9 -1.</_><_>11 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 2 -1.</_><_>11 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 6 -1.</_><_>11 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 2 -1.</_><_>11 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 4 -1.</_><_>11 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 12 15 -1.</_><_>15 8 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 1 4 -1.</_><_>11 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 4 -1.</_><_>11 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 6 -1.</_><_>11 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 6 -1.</_><_>11 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 12 2 -1.</_><_>15 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 5 3 -1.</_><_>11 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 5 6 -1.</_><_>11 13 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 6 3 -1.</_><_>11 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 6 -1.</_><_>11 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 9 -1.</_><_>11 15 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 3 8 -1.</_><_>12 13 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 2 2 -1.</_><_>11 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 3 3 -1.</_><_>11 14 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 13 3 -1.</_><_>11 14 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 1 2 -1.</_><_>11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 2 3 -1.</_><_>11 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 9 4 -1.</_><_>14 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 3 4 -1.</_><_>11 19 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 4 3 -1.</_><_>11 18 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 12 3 -1.</_><_>15 17 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 2 2 -1.</_><_>11 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 4 4 -1.</_><_>11 19 2 2 2.</_><_>13 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 20 7 4 -1.</_><_>11 22 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 22 6 2 -1.</_><_>13 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 22 12 2 -1.</_><_>15 22 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 4 1 -1.</_><_>13 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 6 1 -1.</_><_>13 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 3 1 -1.</_><_>13 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 6 3 -1.</_><_>15 0 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 12 9 -1.</_><_>18 0 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 12 12 -1.</_><_>18 0 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 12 18 -1.</_><_>18 0 6 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 7 2 -1.</_><_>12 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 12 -1.</_><_>12 4 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 10 6 -1.</_><_>12 1 5 3 2.</_><_>17 4 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 11 9 -1.</_><_>12 4 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 3 9 9 -1.</_><_>12 6 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 12 16 -1.</_><_>16 4 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 10 9 -1.</_><_>12 7 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 12 14 -1.</_><_>12 5 6 7 2.</_><_>18 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 2 2 -1.</_><_>12 6 1 1 2.</_><_>13 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 10 -1.</_><_>16 6 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 10 16 -1.</_><_>12 6 5 8 2.</_><_>17 14 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 2 12 -1.</_><_>12 11 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 3 3 -1.</_><_>12 8 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 5 6 -1.</_><_>12 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 4 -1.</_><_>12 7 6 2 2.</_><_>18 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 8 3 -1.</_><_>12 8 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 1 6 -1.</_><_>12 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 6 -1.</_><_>12 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 6 -1.</_><_>12 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 4 6 -1.</_><_>12 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 1 6 -1.</_><_>12 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 1 9 -1.</_><_>12 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 6 -1.</_><_>12 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 9 -1.</_><_>12 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 3 4 -1.</_><_>12 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 4 6 -1.</_><_>12 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 5 4 -1.</_><_>12 11 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 4 -1.</_><_>12 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 6 -1.</_><_>12 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 9 2 -1.</_><_>15 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 3 -1.</_><_>12 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 6 2 -1.</_><_>12 11 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 7 3 -1.</_><_>12 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 2 4 -1.</_><_>12 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 2 6 -1.</_><_>12 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 4 2 -1.</_><_>12 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 3 4 -1.</_><_>12 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 4 4 -1.</_><_>12 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 2 4 -1.</_><_>12 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 4 9 -1.</_><_>12 16 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 12 8 -1.</_><_>18 13 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 1 2 -1.</_><_>12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 1 6 -1.</_><_>12 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 2 4 -1.</_><_>12 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 12 1 -1.</_><_>16 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 5 4 -1.</_><_>12 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 10 6 -1.</_><_>12 14 5 3 2.</_><_>17 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 14 12 5 -1.</_><_>18 14 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 1 4 -1.</_><_>12 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 6 -1.</_><_>12 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 2 6 -1.</_><_>12 20 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 10 1 -1.</_><_>17 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 12 1 -1.</_><_>18 17 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 3 3 -1.</_><_>12 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 8 2 -1.</_><_>16 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 20 3 4 -1.</_><_>12 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 20 6 4 -1.</_><_>12 20 3 2 2.</_><_>15 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 23 4 1 -1.</_><_>14 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 23 12 1 -1.</_><_>18 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 6 4 -1.</_><_>15 0 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 12 -1.</_><_>13 4 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 10 1 -1.</_><_>18 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 6 6 -1.</_><_>13 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 10 4 -1.</_><_>13 1 5 2 2.</_><_>18 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 1 9 -1.</_><_>13 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 8 6 -1.</_><_>13 2 4 3 2.</_><_>17 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 8 8 -1.</_><_>13 3 4 4 2.</_><_>17 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 10 20 -1.</_><_>13 3 5 10 2.</_><_>18 13 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 3 8 6 -1.</_><_>13 5 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 11 12 -1.</_><_>13 10 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 1 2 -1.</_><_>13 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 1 15 -1.</_><_>13 13 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 2 6 -1.</_><_>13 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 4 4 -1.</_><_>13 8 2 2 2.</_><_>15 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 9 10 -1.</_><_>16 8 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 4 14 -1.</_><_>13 15 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 10 10 -1.</_><_>18 8 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 4 -1.</_><_>13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 8 6 -1.</_><_>13 11 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 6 -1.</_><_>13 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 3 4 -1.</_><_>13 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 9 2 -1.</_><_>16 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 9 3 -1.</_><_>13 11 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 3 4 -1.</_><_>13 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 2 -1.</_><_>13 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 1 4 -1.</_><_>13 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 2 2 -1.</_><_>13 14 1 1 2.</_><_>14 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 3 2 -1.</_><_>13 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 2 4 -1.</_><_>13 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 2 1 -1.</_><_>14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 2 3 -1.</_><_>13 18 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 9 7 -1.</_><_>16 17 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 10 6 -1.</_><_>13 17 5 3 2.</_><_>18 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 19 8 4 -1.</_><_>13 19 4 2 2.</_><_>17 21 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 1 6 -1.</_><_>14 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 4 -1.</_><_>14 0 5 2 2.</_><_>19 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 5 15 -1.</_><_>14 5 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 14 -1.</_><_>14 0 5 7 2.</_><_>19 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 9 21 -1.</_><_>14 7 9 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 10 12 -1.</_><_>14 1 5 6 2.</_><_>19 7 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 8 6 -1.</_><_>14 2 4 3 2.</_><_>18 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 10 13 -1.</_><_>19 2 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 9 9 -1.</_><_>14 5 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 6 4 -1.</_><_>14 3 3 2 2.</_><_>17 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 8 14 -1.</_><_>14 3 4 7 2.</_><_>18 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 10 3 -1.</_><_>14 4 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 4 8 -1.</_><_>14 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 4 8 12 -1.</_><_>14 4 4 6 2.</_><_>18 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 8 10 -1.</_><_>14 5 4 5 2.</_><_>18 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 5 6 -1.</_><_>14 7 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 6 6 -1.</_><_>14 7 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 3 4 -1.</_><_>15 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 2 6 -1.</_><_>14 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 6 3 6 -1.</_><_>14 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 2 2 -1.</_><_>15 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 8 9 -1.</_><_>18 7 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 2 4 -1.</_><_>14 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 3 4 -1.</_><_>14 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 6 -1.</_><_>14 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 9 11 -1.</_><_>17 9 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 4 2 -1.</_><_>14 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 6 3 -1.</_><_>14 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 10 4 -1.</_><_>14 10 5 2 2.</_><_>19 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 1 4 -1.</_><_>14 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 3 4 -1.</_><_>14 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 10 7 -1.</_><_>19 11 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 2 4 -1.</_><_>14 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 8 6 -1.</_><_>18 12 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 2 4 -1.</_><_>14 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 2 6 -1.</_><_>14 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 3 9 -1.</_><_>14 16 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 6 2 -1.</_><_>14 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 2 4 -1.</_><_>14 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 2 10 -1.</_><_>14 19 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 9 4 -1.</_><_>17 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 2 2 -1.</_><_>14 17 1 1 2.</_><_>15 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 2 7 -1.</_><_>15 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 2 4 -1.</_><_>14 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 17 8 1 -1.</_><_>18 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 18 10 3 -1.</_><_>14 19 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 19 3 4 -1.</_><_>15 19 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 19 6 5 -1.</_><_>16 19 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 3 1 -1.</_><_>15 22 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 2 2 -1.</_><_>14 22 1 1 2.</_><_>15 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 23 4 1 -1.</_><_>16 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 2 1 -1.</_><_>16 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 1 6 -1.</_><_>15 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 2 4 -1.</_><_>16 0 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 6 2 -1.</_><_>17 0 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 9 15 -1.</_><_>18 0 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 4 9 -1.</_><_>15 3 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 9 8 -1.</_><_>15 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 6 6 -1.</_><_>15 1 3 3 2.</_><_>18 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 8 10 -1.</_><_>19 1 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 7 15 -1.</_><_>15 6 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 7 22 -1.</_><_>15 13 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 8 4 -1.</_><_>15 3 4 2 2.</_><_>19 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 5 12 -1.</_><_>15 7 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 9 12 -1.</_><_>15 7 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 2 3 -1.</_><_>15 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 3 -1.</_><_>15 5 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 1 3 -1.</_><_>15 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 6 6 -1.</_><_>15 8 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 4 6 -1.</_><_>15 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 2 3 -1.</_><_>15 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 9 6 -1.</_><_>18 7 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 6 8 -1.</_><_>17 8 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 2 6 -1.</_><_>15 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 4 3 -1.</_><_>15 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 8 10 -1.</_><_>15 11 4 5 2.</_><_>19 16 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 11 5 4 -1.</_><_>15 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 2 2 -1.</_><_>15 12 1 1 2.</_><_>16 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 1 4 -1.</_><_>15 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 9 8 -1.</_><_>18 12 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 4 4 -1.</_><_>15 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 5 3 -1.</_><_>15 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 2 2 -1.</_><_>15 13 1 1 2.</_><_>16 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 4 -1.</_><_>18 13 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 9 3 -1.</_><_>18 15 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 9 4 -1.</_><_>18 15 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 16 2 2 -1.</_><_>15 16 1 1 2.</_><_>16 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 16 6 4 -1.</_><_>15 16 3 2 2.</_><_>18 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 18 9 6 -1.</_><_>15 20 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 19 6 3 -1.</_><_>17 19 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 20 2 2 -1.</_><_>15 20 1 1 2.</_><_>16 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 1 2 -1.</_><_>15 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 3 1 -1.</_><_>16 21 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 2 2 -1.</_><_>15 21 1 1 2.</_><_>16 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 6 3 -1.</_><_>17 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 9 2 -1.</_><_>18 21 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 22 2 2 -1.</_><_>15 22 1 1 2.</_><_>16 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 23 9 1 -1.</_><_>18 23 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 2 2 -1.</_><_>16 0 1 1 2.</_><_>17 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 1 15 -1.</_><_>16 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 2 12 -1.</_><_>17 0 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 4 1 -1.</_><_>18 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 6 1 -1.</_><_>19 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 3 18 -1.</_><_>16 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 8 1 -1.</_><_>20 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 1 3 -1.</_><_>16 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 2 2 -1.</_><_>16 1 1 1 2.</_><_>17 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 3 12 -1.</_><_>16 5 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 1 12 -1.</_><_>16 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 2 14 -1.</_><_>16 2 1 7 2.</_><_>17 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 6 8 -1.</_><_>16 2 3 4 2.</_><_>19 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 6 10 -1.</_><_>16 2 3 5 2.</_><_>19 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 6 3 -1.</_><_>16 3 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 8 14 -1.</_><_>20 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 4 1 6 -1.</_><_>16 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 4 6 15 -1.</_><_>19 4 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 5 4 4 -1.</_><_>16 5 2 2 2.</_><_>18 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 5 8 9 -1.</_><_>20 5 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 3 3 -1.</_><_>16 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 3 10 -1.</_><_>17 9 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 3 2 -1.</_><_>17 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 3 4 -1.</_><_>16 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 8 2 -1.</_><_>20 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 12 3 4 -1.</_><_>16 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 12 8 4 -1.</_><_>20 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 2 4 -1.</_><_>16 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 8 1 -1.</_><_>20 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 8 3 -1.</_><_>20 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 14 8 4 -1.</_><_>20 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 18 8 6 -1.</_><_>16 20 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 20 2 2 -1.</_><_>16 20 1 1 2.</_><_>17 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 6 3 -1.</_><_>18 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 1 2 -1.</_><_>16 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 6 2 -1.</_><_>18 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 23 6 1 -1.</_><_>18 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 23 8 1 -1.</_><_>20 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 2 2 -1.</_><_>17 0 1 1 2.</_><_>18 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 6 18 -1.</_><_>19 0 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 6 6 -1.</_><_>17 0 3 3 2.</_><_>20 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 7 18 -1.</_><_>17 6 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 2 1 -1.</_><_>18 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 1 12 -1.</_><_>17 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 4 3 -1.</_><_>17 3 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 6 9 -1.</_><_>19 3 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 5 12 -1.</_><_>17 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 6 10 -1.</_><_>17 9 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 6 10 -1.</_><_>19 6 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 3 8 -1.</_><_>17 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 4 3 -1.</_><_>17 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 7 6 2 -1.</_><_>17 8 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 8 6 7 -1.</_><_>19 8 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 6 12 -1.</_><_>19 9 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 1 4 -1.</_><_>17 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 3 2 -1.</_><_>18 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 10 4 12 -1.</_><_>17 14 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 3 8 -1.</_><_>18 11 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 3 4 -1.</_><_>17 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 4 8 -1.</_><_>17 12 2 4 2.</_><_>19 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 13 6 9 -1.</_><_>19 13 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 15 4 5 -1.</_><_>19 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 17 2 2 -1.</_><_>17 17 1 1 2.</_><_>18 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 21 2 2 -1.</_><_>17 21 1 1 2.</_><_>18 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 21 6 3 -1.</_><_>19 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 22 6 2 -1.</_><_>19 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 22 3 2 -1.</_><_>17 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 23 6 1 -1.</_><_>19 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 23 6 1 -1.</_><_>20 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 2 2 -1.</_><_>18 0 1 1 2.</_><_>19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 4 1 -1.</_><_>20 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 2 -1.</_><_>20 0 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 1 -1.</_><_>21 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 14 -1.</_><_>21 0 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 4 9 -1.</_><_>18 3 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 4 10 -1.</_><_>18 1 2 5 2.</_><_>20 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 2 2 2 -1.</_><_>18 2 1 1 2.</_><_>19 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 6 14 -1.</_><_>20 3 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 3 18 -1.</_><_>18 9 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 4 1 -1.</_><_>20 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 3 12 -1.</_><_>18 9 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 5 9 -1.</_><_>18 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 4 5 -1.</_><_>20 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 7 2 2 -1.</_><_>18 7 1 1 2.</_><_>19 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 6 7 -1.</_><_>20 8 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 4 9 -1.</_><_>20 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 8 -1.</_><_>20 9 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 9 -1.</_><_>20 9 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 12 -1.</_><_>18 9 3 6 2.</_><_>21 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 2 11 -1.</_><_>19 10 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 6 5 -1.</_><_>20 10 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 10 6 9 -1.</_><_>20 10 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 3 6 -1.</_><_>19 14 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 6 7 -1.</_><_>20 14 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 3 8 -1.</_><_>18 18 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 16 1 3 -1.</_><_>18 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 19 6 3 -1.</_><_>21 19 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 2 2 -1.</_><_>18 21 1 1 2.</_><_>19 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 6 2 -1.</_><_>20 22 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 5 2 -1.</_><_>18 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 23 6 1 -1.</_><_>21 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 1 -1.</_><_>21 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 2 -1.</_><_>21 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 14 -1.</_><_>19 0 2 7 2.</_><_>21 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 5 24 -1.</_><_>19 12 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 2 15 -1.</_><_>19 6 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 2 4 12 -1.</_><_>19 2 2 6 2.</_><_>21 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 3 2 2 -1.</_><_>19 3 1 1 2.</_><_>20 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 3 1 18 -1.</_><_>19 9 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 4 3 1 -1.</_><_>20 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 4 3 15 -1.</_><_>19 9 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 3 7 -1.</_><_>20 5 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 6 2 2 -1.</_><_>19 6 1 1 2.</_><_>20 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 6 5 15 -1.</_><_>19 11 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 14 2 2 -1.</_><_>19 14 1 1 2.</_><_>20 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 16 2 2 -1.</_><_>19 16 1 1 2.</_><_>20 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 17 4 2 -1.</_><_>19 17 2 1 2.</_><_>21 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 18 3 1 -1.</_><_>20 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 18 2 2 -1.</_><_>19 18 1 1 2.</_><_>20 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 19 2 2 -1.</_><_>19 19 1 1 2.</_><_>20 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 20 2 2 -1.</_><_>19 20 1 1 2.</_><_>20 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 21 1 2 -1.</_><_>19 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 21 5 2 -1.</_><_>19 22 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 22 4 1 -1.</_><_>21 22 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 22 4 2 -1.</_><_>21 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 23 4 1 -1.</_><_>21 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 2 1 -1.</_><_>21 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 2 2 -1.</_><_>20 0 1 1 2.</_><_>21 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 1 -1.</_><_>22 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 2 -1.</_><_>22 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>20 0 2 2 2.</_><_>22 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 3 -1.</_><_>22 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 12 -1.</_><_>20 0 2 6 2.</_><_>22 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 2 -1.</_><_>20 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>20 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 2 2 -1.</_><_>20 1 1 1 2.</_><_>21 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 1 4 8 -1.</_><_>20 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 2 2 -1.</_><_>20 3 1 1 2.</_><_>21 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 3 12 -1.</_><_>21 3 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 10 -1.</_><_>22 3 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 12 -1.</_><_>20 9 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 2 10 -1.</_><_>20 4 1 5 2.</_><_>21 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 2 2 -1.</_><_>20 7 1 1 2.</_><_>21 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 3 3 -1.</_><_>21 7 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 7 4 2 -1.</_><_>20 7 2 1 2.</_><_>22 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 2 2 -1.</_><_>20 9 1 1 2.</_><_>21 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 3 15 -1.</_><_>21 9 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 11 2 2 -1.</_><_>20 11 1 1 2.</_><_>21 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 12 1 12 -1.</_><_>20 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 18 3 1 -1.</_><_>21 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 2 2 -1.</_><_>20 19 1 1 2.</_><_>21 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 2 2 -1.</_><_>20 20 1 1 2.</_><_>21 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 20 4 4 -1.</_><_>20 20 2 2 2.</_><_>22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 21 4 3 -1.</_><_>22 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 4 1 -1.</_><_>22 22 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 2 2 -1.</_><_>20 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 4 2 -1.</_><_>20 23 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 23 4 1 -1.</_><_>22 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 3 10 -1.</_><_>22 0 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 3 23 -1.</_><_>22 0 1 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 2 4 -1.</_><_>21 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 2 2 -1.</_><_>21 2 1 1 2.</_><_>22 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 3 5 -1.</_><_>22 2 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 3 9 -1.</_><_>22 2 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 2 2 -1.</_><_>21 6 1 1 2.</_><_>22 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 1 9 -1.</_><_>21 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 6 3 8 -1.</_><_>21 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 8 3 8 -1.</_><_>22 8 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 9 3 1 -1.</_><_>22 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 11 3 1 -1.</_><_>22 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 13 3 1 -1.</_><_>22 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 13 3 2 -1.</_><_>22 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 13 2 8 -1.</_><_>21 13 1 4 2.</_><_>22 17 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 3 1 -1.</_><_>22 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 2 2 -1.</_><_>21 14 1 1 2.</_><_>22 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 15 2 1 -1.</_><_>22 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 15 3 1 -1.</_><_>22 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 16 2 8 -1.</_><_>22 16 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 18 2 2 -1.</_><_>21 18 1 1 2.</_><_>22 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 18 2 6 -1.</_><_>21 20 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 20 3 4 -1.</_><_>21 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 21 2 1 -1.</_><_>22 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 22 3 2 -1.</_><_>21 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 23 2 1 -1.</_><_>22 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 2 -1.</_><_>23 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 4 -1.</_><_>22 0 1 2 2.</_><_>23 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 13 -1.</_><_>23 0 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 4 -1.</_><_>22 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 6 -1.</_><_>22 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 14 -1.</_><_>23 1 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 4 -1.</_><_>22 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 7 -1.</_><_>23 5 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 15 -1.</_><_>23 5 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 1 -1.</_><_>23 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 2 -1.</_><_>23 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 12 -1.</_><_>23 6 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 4 -1.</_><_>22 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 9 2 8 -1.</_><_>23 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 12 2 2 -1.</_><_>22 12 1 1 2.</_><_>23 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 15 2 6 -1.</_><_>22 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 2 1 -1.</_><_>23 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 2 2 -1.</_><_>22 18 1 1 2.</_><_>23 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 2 3 -1.</_><_>23 18 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 18 2 6 -1.</_><_>23 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 20 2 4 -1.</_><_>22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 21 2 1 -1.</_><_>23 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 21 2 2 -1.</_><_>23 21 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 22 2 1 -1.</_><_>23 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 22 2 2 -1.</_><_>22 22 1 1 2.</_><_>23 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 22 2 2 -1.</_><_>23 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 23 2 1 -1.</_><_>23 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 4 -1.</_><_>23 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 6 -1.</_><_>23 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 6 -1.</_><_>23 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 8 -1.</_><_>23 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 0 1 22 -1.</_><_>23 11 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 1 1 4 -1.</_><_>23 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 1 1 6 -1.</_><_>23 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 1 1 18 -1.</_><_>23 10 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 1 1 22 -1.</_><_>23 12 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 2 1 9 -1.</_><_>23 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 4 -1.</_><_>23 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 10 -1.</_><_>23 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 12 -1.</_><_>23 10 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 16 -1.</_><_>23 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 5 1 10 -1.</_><_>23 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 6 1 12 -1.</_><_>23 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 8 1 4 -1.</_><_>23 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 8 1 15 -1.</_><_>23 13 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 9 1 6 -1.</_><_>23 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 11 1 6 -1.</_><_>23 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 12 1 6 -1.</_><_>23 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 12 1 9 -1.</_><_>23 15 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 13 1 4 -1.</_><_>23 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 14 1 10 -1.</_><_>23 19 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 15 1 6 -1.</_><_>23 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 15 1 9 -1.</_><_>23 18 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 16 1 8 -1.</_><_>23 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 17 1 6 -1.</_><_>23 20 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 18 1 6 -1.</_><_>23 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 18 1 6 -1.</_><_>23 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 19 1 4 -1.</_><_>23 21 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 20 1 4 -1.</_><_>23 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 22 1 2 -1.</_><_>23 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
