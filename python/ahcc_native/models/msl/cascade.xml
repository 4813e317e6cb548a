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
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.5944273</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 600 -0.10495843</internalNodes>
          <leafValues>0.7250859 -0.6923077</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.13943046</internalNodes>
          <leafValues>-0.53945374 0.53851914</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.08704187</internalNodes>
          <leafValues>-0.41055417 0.42019856</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0042865137</internalNodes>
          <leafValues>-0.7301346 0.12634166</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.04276802</internalNodes>
          <leafValues>-0.20354262 0.421326</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0047560907</internalNodes>
          <leafValues>0.12023527 -0.634701</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.034836933</internalNodes>
          <leafValues>-0.20746063 0.35910836</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.0061770687</internalNodes>
          <leafValues>-0.60796076 0.11282168</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.2687916</internalNodes>
          <leafValues>-0.09012007 0.705405</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.0740847</internalNodes>
          <leafValues>-0.09506019 0.65294904</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.004413533</internalNodes>
          <leafValues>0.09177702 -0.757214</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.007699716</internalNodes>
          <leafValues>0.19289613 -0.28630018</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.5028018</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 43 0.14626208</internalNodes>
          <leafValues>-0.5666259 0.6457235</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.15240975</internalNodes>
          <leafValues>0.47230917 -0.48885947</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.15730712</internalNodes>
          <leafValues>-0.33077908 0.3199183</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.029558778</internalNodes>
          <leafValues>0.4737365 -0.19004738</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.007358023</internalNodes>
          <leafValues>-0.695114 0.10946837</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.02050228</internalNodes>
          <leafValues>-0.18761863 0.41446617</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.006495214</internalNodes>
          <leafValues>-0.7846575 0.09260451</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.004083474</internalNodes>
          <leafValues>0.29393676 -0.21915938</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.008892721</internalNodes>
          <leafValues>-0.6826346 0.087346144</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.017994527</internalNodes>
          <leafValues>0.3856589 -0.16145796</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.046019226</internalNodes>
          <leafValues>-0.1678511 0.42329487</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.019054838</internalNodes>
          <leafValues>0.42025962 -0.12003629</leafValues></_>
        <_>
          <internalNodes>0 -1 783 0.0057305032</internalNodes>
          <leafValues>0.04363725 -0.8192802</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.29505056</internalNodes>
          <leafValues>-0.06488772 0.8546052</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0006380008</internalNodes>
          <leafValues>0.18842459 -0.27212173</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.005601414</internalNodes>
          <leafValues>0.06815204 -0.76255625</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0053056115</internalNodes>
          <leafValues>-0.84855413 0.040038373</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.016600804</internalNodes>
          <leafValues>-0.12266681 0.3698437</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.4453905</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 57 0.22084136</internalNodes>
          <leafValues>-0.43690443 0.55008787</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.042071864</internalNodes>
          <leafValues>0.3514594 -0.54731554</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.03542555</internalNodes>
          <leafValues>-0.29620245 0.3532561</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.015401093</internalNodes>
          <leafValues>0.34252548 -0.23297384</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0009745414</internalNodes>
          <leafValues>0.19254348 -0.29129446</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.028059322</internalNodes>
          <leafValues>0.5497003 -0.1156989</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.0112629365</internalNodes>
          <leafValues>-0.54493064 0.12988915</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.14441203</internalNodes>
          <leafValues>0.4884822 -0.14445934</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.043075718</internalNodes>
          <leafValues>-0.26335222 0.24330811</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.0055377455</internalNodes>
          <leafValues>-0.80614716 0.056168087</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.043640867</internalNodes>
          <leafValues>-0.12762648 0.46510372</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.22868173</internalNodes>
          <leafValues>-0.06401602 0.79056954</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0010815159</internalNodes>
          <leafValues>0.24245292 -0.25960317</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.017263852</internalNodes>
          <leafValues>0.2986267 -0.17444989</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.006036981</internalNodes>
          <leafValues>0.084373295 -0.7546014</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.006643854</internalNodes>
          <leafValues>-0.75279003 0.04281574</leafValues></_>
        <_>
          <internalNodes>0 -1 942 0.0051793098</internalNodes>
          <leafValues>0.0653442 -0.5390299</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.0041512325</internalNodes>
          <leafValues>0.06404573 -0.5055106</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.039392874</internalNodes>
          <leafValues>0.4600523 -0.08676704</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.000738266</internalNodes>
          <leafValues>0.18168439 -0.25422174</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.015095065</internalNodes>
          <leafValues>-0.15234087 0.29467767</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.02049442</internalNodes>
          <leafValues>-0.15255728 0.3040588</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.011004597</internalNodes>
          <leafValues>0.039908927 -0.8622715</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.018882962</internalNodes>
          <leafValues>0.31503823 -0.12714228</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.3599902</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 414 0.12105644</internalNodes>
          <leafValues>-0.51487255 0.40926245</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.17689867</internalNodes>
          <leafValues>-0.45138934 0.32694674</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.006016549</internalNodes>
          <leafValues>0.24090357 -0.38538572</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.0113224285</internalNodes>
          <leafValues>-0.6872863 0.12806003</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.0153156165</internalNodes>
          <leafValues>0.27013877 -0.21292524</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0052205636</internalNodes>
          <leafValues>-0.61949223 0.10037655</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.0013086866</internalNodes>
          <leafValues>0.20898226 -0.32971257</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.004955231</internalNodes>
          <leafValues>-0.6284426 0.033388853</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.028334405</internalNodes>
          <leafValues>-0.12126346 0.3994415</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -0.014902554</internalNodes>
          <leafValues>0.36214995 -0.17528215</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.00069138996</internalNodes>
          <leafValues>-0.15686399 0.27451995</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.2986651</internalNodes>
          <leafValues>-0.06951087 0.84078413</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.048106477</internalNodes>
          <leafValues>0.51488775 -0.059313517</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.0057304576</internalNodes>
          <leafValues>-0.7586616 0.0644828</leafValues></_>
        <_>
          <internalNodes>0 -1 647 -0.0058819046</internalNodes>
          <leafValues>-0.6264016 0.03904866</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.019291408</internalNodes>
          <leafValues>0.27783704 -0.13024661</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.039358247</internalNodes>
          <leafValues>-0.11079029 0.34136146</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.28815642</internalNodes>
          <leafValues>-0.14205576 0.29511628</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.0004899071</internalNodes>
          <leafValues>0.1759978 -0.22224893</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.010395451</internalNodes>
          <leafValues>-0.6666882 0.059788465</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.0056632366</internalNodes>
          <leafValues>0.026890112 -0.8432718</leafValues></_>
        <_>
          <internalNodes>0 -1 913 0.032073647</internalNodes>
          <leafValues>-0.14253657 0.22001198</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.14027703</internalNodes>
          <leafValues>-0.0708167 0.47359055</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.0038724258</internalNodes>
          <leafValues>0.23554677 -0.15283953</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0011964977</internalNodes>
          <leafValues>-0.19058919 0.21314128</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.16925573</internalNodes>
          <leafValues>0.55168253 -0.054704644</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 0.008609573</internalNodes>
          <leafValues>0.049051695 -0.7218247</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.015122478</internalNodes>
          <leafValues>-0.7588579 0.035179704</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.008098821</internalNodes>
          <leafValues>-0.58812904 0.0429806</leafValues></_>
        <_>
          <internalNodes>0 -1 733 0.011986325</internalNodes>
          <leafValues>0.034199778 -0.76173115</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.0065603126</internalNodes>
          <leafValues>-0.7398142 0.02985855</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.3017482</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 413 0.15585378</internalNodes>
          <leafValues>-0.42092603 0.47202653</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.00416532</internalNodes>
          <leafValues>0.26420644 -0.37870994</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.024451189</internalNodes>
          <leafValues>-0.34472248 0.2493406</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.025931451</internalNodes>
          <leafValues>-0.11089852 0.42290515</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.000992361</internalNodes>
          <leafValues>0.054223523 -0.39876902</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.041621186</internalNodes>
          <leafValues>0.5518324 -0.069197364</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.00247229</internalNodes>
          <leafValues>-0.15981251 0.27965257</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.008961221</internalNodes>
          <leafValues>-0.6841301 0.098783955</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.06406251</internalNodes>
          <leafValues>-0.11205544 0.5268941</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.032783158</internalNodes>
          <leafValues>0.44378954 -0.10049807</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.017333496</internalNodes>
          <leafValues>0.26749584 -0.13348053</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.025275443</internalNodes>
          <leafValues>-0.116166875 0.27807608</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.0102682905</internalNodes>
          <leafValues>0.07959501 -0.4154864</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.29638207</internalNodes>
          <leafValues>-0.046247948 0.8471231</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.0014807705</internalNodes>
          <leafValues>0.17987365 -0.1873184</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.007844919</internalNodes>
          <leafValues>-0.4915595 0.06277942</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.011273898</internalNodes>
          <leafValues>-0.11538126 0.2754845</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.14646591</internalNodes>
          <leafValues>-0.07652781 0.42426613</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0017890931</internalNodes>
          <leafValues>0.14337394 -0.20624295</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0042083254</internalNodes>
          <leafValues>0.05897232 -0.51446277</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.007361696</internalNodes>
          <leafValues>-0.1414027 0.20179683</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.0041943523</internalNodes>
          <leafValues>-0.14614156 0.23610947</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.01640577</internalNodes>
          <leafValues>0.038400285 -0.79184395</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.33772504</internalNodes>
          <leafValues>0.6568546 -0.05027528</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.006822831</internalNodes>
          <leafValues>0.16340457 -0.17509551</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.010213952</internalNodes>
          <leafValues>0.24512756 -0.1103617</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.021736965</internalNodes>
          <leafValues>0.34809133 -0.08680572</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.018702019</internalNodes>
          <leafValues>0.4557343 -0.063824475</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.19575286</internalNodes>
          <leafValues>-0.045444988 0.6282985</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.00039040582</internalNodes>
          <leafValues>0.15692416 -0.21788572</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.29348445</internalNodes>
          <leafValues>0.48336926 -0.060514383</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.0040502194</internalNodes>
          <leafValues>-0.4329853 0.060805567</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.005870506</internalNodes>
          <leafValues>-0.6536766 0.036307704</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 -0.0053233807</internalNodes>
          <leafValues>0.25205627 -0.10930099</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.008495491</internalNodes>
          <leafValues>-0.12743485 0.28297403</leafValues></_>
        <_>
          <internalNodes>0 -1 961 0.003414339</internalNodes>
          <leafValues>0.03931098 -0.78339475</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.01726482</internalNodes>
          <leafValues>0.3912006 -0.07332971</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.07186497</internalNodes>
          <leafValues>-0.042525887 0.6129031</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 -0.00032857386</internalNodes>
          <leafValues>0.27120474 -0.0884599</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 0.008785129</internalNodes>
          <leafValues>0.04206887 -0.7369574</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.0066458955</internalNodes>
          <leafValues>0.02526396 -0.75610083</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.0077828267</internalNodes>
          <leafValues>0.037889324 -0.55209273</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-1.3374709</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 68 0.123275846</internalNodes>
          <leafValues>-0.3508921 0.44293478</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.06520091</internalNodes>
          <leafValues>-0.4464674 0.21981165</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0025850814</internalNodes>
          <leafValues>0.17637756 -0.37700635</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.0027881067</internalNodes>
          <leafValues>-0.14501199 0.31281358</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.001180413</internalNodes>
          <leafValues>0.21737531 -0.20507897</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.008028857</internalNodes>
          <leafValues>0.2820504 -0.16232628</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 -0.0043873303</internalNodes>
          <leafValues>0.3259904 -0.1348056</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.0099929795</internalNodes>
          <leafValues>0.05278873 -0.5648997</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.006589631</internalNodes>
          <leafValues>-0.57098895 0.061534904</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.0011157317</internalNodes>
          <leafValues>-0.15586677 0.23564778</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.02917228</internalNodes>
          <leafValues>-0.105033435 0.4277348</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.10566482</internalNodes>
          <leafValues>-0.06664574 0.47450268</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.00054294965</internalNodes>
          <leafValues>0.15068409 -0.2423055</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.0027605123</internalNodes>
          <leafValues>-0.1523572 0.23655744</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.025797285</internalNodes>
          <leafValues>-0.0775921 0.42526063</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.00564856</internalNodes>
          <leafValues>-0.43770573 0.06865749</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.003331964</internalNodes>
          <leafValues>0.044986174 -0.5954316</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.027417108</internalNodes>
          <leafValues>-0.07823551 0.3717767</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.45602828</internalNodes>
          <leafValues>-0.039659303 0.9649818</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.0004015455</internalNodes>
          <leafValues>-0.074346974 0.31288615</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0010698214</internalNodes>
          <leafValues>0.1260355 -0.2128341</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.017473426</internalNodes>
          <leafValues>-0.10076746 0.32942572</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.016054228</internalNodes>
          <leafValues>0.35503218 -0.06432582</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.0019849518</internalNodes>
          <leafValues>-0.3388845 0.07164794</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 -0.0068375124</internalNodes>
          <leafValues>0.25325522 -0.09866206</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.05596459</internalNodes>
          <leafValues>-0.20709531 0.122266814</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.0045535453</internalNodes>
          <leafValues>0.032900058 -0.66393083</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 0.00047605304</internalNodes>
          <leafValues>-0.08180135 0.33717656</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.0067289537</internalNodes>
          <leafValues>-0.6626696 0.041741524</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.0003230903</internalNodes>
          <leafValues>0.25141045 -0.09423864</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.0073552253</internalNodes>
          <leafValues>-0.70975536 0.030503146</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.040858544</internalNodes>
          <leafValues>0.39439312 -0.056347184</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.01692634</internalNodes>
          <leafValues>-0.74003124 0.03270347</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.20528461</internalNodes>
          <leafValues>0.8710839 -0.031225322</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.009247854</internalNodes>
          <leafValues>0.19247708 -0.10734825</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.14680481</internalNodes>
          <leafValues>0.5716265 -0.035749312</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.008802331</internalNodes>
          <leafValues>-0.73213404 0.035866592</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.0048546134</internalNodes>
          <leafValues>0.021701464 -0.7536236</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.2318007</internalNodes>
          <leafValues>0.63414365 -0.038774647</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.8664566</internalNodes>
          <leafValues>-0.9478042 0.027628127</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.00051195046</internalNodes>
          <leafValues>0.150178 -0.15021053</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.007222591</internalNodes>
          <leafValues>0.034110785 -0.6322889</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.3442238</internalNodes>
          <leafValues>-0.04253215 0.6131122</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.0016567516</internalNodes>
          <leafValues>0.1105807 -0.2095768</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0018951064</internalNodes>
          <leafValues>-0.13225685 0.23320612</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.0008246774</internalNodes>
          <leafValues>0.1481422 -0.16254768</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 0.0006914433</internalNodes>
          <leafValues>-0.060363766 0.37764394</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.034912385</internalNodes>
          <leafValues>-0.116820775 0.17782672</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.0007135262</internalNodes>
          <leafValues>0.17700373 -0.12857373</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.011133036</internalNodes>
          <leafValues>0.29383937 -0.071900114</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.004019305</internalNodes>
          <leafValues>-0.7578894 0.030066893</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.006192957</internalNodes>
          <leafValues>-0.12467621 0.18774465</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.2994202</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 461 0.040308975</internalNodes>
          <leafValues>-0.4757658 0.3056962</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 0.038739182</internalNodes>
          <leafValues>-0.25255597 0.3360313</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.008245517</internalNodes>
          <leafValues>-0.35696915 0.194024</leafValues></_>
        <_>
          <internalNodes>0 -1 671 0.0078024724</internalNodes>
          <leafValues>-0.32332546 0.25164053</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.031442903</internalNodes>
          <leafValues>0.29687247 -0.19815017</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.016350342</internalNodes>
          <leafValues>-0.7239438 0.032161526</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.005010643</internalNodes>
          <leafValues>0.078063965 -0.4736667</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0057309163</internalNodes>
          <leafValues>-0.112745665 0.32918248</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.001487891</internalNodes>
          <leafValues>0.13593006 -0.24895978</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.015449499</internalNodes>
          <leafValues>-0.14950475 0.23678443</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.016911786</internalNodes>
          <leafValues>-0.51615435 0.0900731</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -0.0017505611</internalNodes>
          <leafValues>-0.18589994 0.15620905</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.011949679</internalNodes>
          <leafValues>-0.11650333 0.26700613</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.0020196638</internalNodes>
          <leafValues>0.16006042 -0.19883834</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.0073456895</internalNodes>
          <leafValues>-0.48310485 0.07217357</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.0063596778</internalNodes>
          <leafValues>-0.30325794 0.09515922</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 -0.0020770289</internalNodes>
          <leafValues>-0.19781435 0.14894336</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.36090603</internalNodes>
          <leafValues>0.64603883 -0.047115833</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.004496925</internalNodes>
          <leafValues>0.060193934 -0.5483582</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.0015647754</internalNodes>
          <leafValues>0.1247429 -0.192718</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.012863085</internalNodes>
          <leafValues>-0.09769355 0.30369624</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.00046118713</internalNodes>
          <leafValues>-0.1487209 0.17338984</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 0.00018111468</internalNodes>
          <leafValues>-0.10648346 0.22757825</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.00013444398</internalNodes>
          <leafValues>0.20903945 -0.120191954</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.004473492</internalNodes>
          <leafValues>0.06344142 -0.4100702</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.007130403</internalNodes>
          <leafValues>0.035556722 -0.6494161</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.0053634057</internalNodes>
          <leafValues>-0.4368702 0.04856876</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00729442</internalNodes>
          <leafValues>0.15874654 -0.14553538</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0068269745</internalNodes>
          <leafValues>-0.07314615 0.41277364</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.00020915264</internalNodes>
          <leafValues>0.18358847 -0.15609857</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.0947157</internalNodes>
          <leafValues>0.035119276 -0.62564725</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.007858959</internalNodes>
          <leafValues>0.03527102 -0.57114035</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.0074648783</internalNodes>
          <leafValues>0.05242673 -0.38816047</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.007830957</internalNodes>
          <leafValues>-0.19084391 0.10913254</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.01289784</internalNodes>
          <leafValues>-0.09498461 0.25127542</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.0009161099</internalNodes>
          <leafValues>0.22824132 -0.13013123</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.022939842</internalNodes>
          <leafValues>-0.12010371 0.22890256</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0002446517</internalNodes>
          <leafValues>0.10319552 -0.25487342</leafValues></_>
        <_>
          <internalNodes>0 -1 884 -9.100916e-05</internalNodes>
          <leafValues>-0.12454761 0.18827614</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.03409781</internalNodes>
          <leafValues>-0.06528099 0.32740566</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.009430522</internalNodes>
          <leafValues>0.0519958 -0.5275861</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 0.00023775501</internalNodes>
          <leafValues>-0.09950827 0.23261331</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.120489806</internalNodes>
          <leafValues>-0.15001462 0.16242498</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.07494452</internalNodes>
          <leafValues>0.39009345 -0.06751383</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.57456106</internalNodes>
          <leafValues>0.8047087 -0.026866904</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.004536177</internalNodes>
          <leafValues>-0.44081816 0.06031072</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.00022979014</internalNodes>
          <leafValues>0.23871396 -0.10128048</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.0079812575</internalNodes>
          <leafValues>0.050735183 -0.46123007</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.04028038</internalNodes>
          <leafValues>-0.055144776 0.4607328</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.0021304975</internalNodes>
          <leafValues>0.13283181 -0.18801168</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.0054630823</internalNodes>
          <leafValues>-0.3746236 0.08310527</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2734609</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 163 0.021398552</internalNodes>
          <leafValues>-0.30844155 0.43024963</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.013208095</internalNodes>
          <leafValues>0.18151174 -0.34295374</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.012462322</internalNodes>
          <leafValues>-0.1447388 0.44276127</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 -0.036807846</internalNodes>
          <leafValues>0.43692845 -0.13658105</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.017502788</internalNodes>
          <leafValues>0.13036366 -0.3992947</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.00038526737</internalNodes>
          <leafValues>-0.12679796 0.42390323</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.0006456147</internalNodes>
          <leafValues>0.17518826 -0.2254267</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.015894795</internalNodes>
          <leafValues>-0.14165835 0.29557878</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 0.0048839226</internalNodes>
          <leafValues>-0.18153147 0.23153602</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.0002734316</internalNodes>
          <leafValues>0.29112768 -0.119860426</leafValues></_>
        <_>
          <internalNodes>0 -1 3 0.0020928457</internalNodes>
          <leafValues>0.16572733 -0.21264546</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.003555995</internalNodes>
          <leafValues>-0.10852308 0.29751453</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 0.0018872363</internalNodes>
          <leafValues>0.115268745 -0.26340735</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.01131673</internalNodes>
          <leafValues>-0.063963935 0.4462435</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0059434357</internalNodes>
          <leafValues>0.23104718 -0.13194048</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.0021379222</internalNodes>
          <leafValues>-0.27431408 0.09551163</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.0020984232</internalNodes>
          <leafValues>-0.09962108 0.27009898</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.00672532</internalNodes>
          <leafValues>-0.5621226 0.051652994</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.008508597</internalNodes>
          <leafValues>0.27072012 -0.110744365</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.006983674</internalNodes>
          <leafValues>-0.20387661 0.13582155</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0038317936</internalNodes>
          <leafValues>0.10956052 -0.2638668</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.11289089</internalNodes>
          <leafValues>-0.33836582 0.0883364</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.0010029487</internalNodes>
          <leafValues>-0.11539926 0.21667013</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.03021057</internalNodes>
          <leafValues>0.37664148 -0.07282589</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.0045211697</internalNodes>
          <leafValues>0.04427108 -0.62590766</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.00031121843</internalNodes>
          <leafValues>0.2811479 -0.08953738</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.03143725</internalNodes>
          <leafValues>-0.112510614 0.20529214</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.0039700493</internalNodes>
          <leafValues>0.04143721 -0.5534281</leafValues></_>
        <_>
          <internalNodes>0 -1 731 0.00044269336</internalNodes>
          <leafValues>-0.067873344 0.39264813</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.0059536565</internalNodes>
          <leafValues>-0.43143246 0.06356717</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0046659578</internalNodes>
          <leafValues>-0.54099864 0.03643383</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 0.002114133</internalNodes>
          <leafValues>-0.115909636 0.20961078</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.053804025</internalNodes>
          <leafValues>0.74121547 -0.026643477</leafValues></_>
        <_>
          <internalNodes>0 -1 716 0.005976354</internalNodes>
          <leafValues>0.06402886 -0.40811116</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.0001817488</internalNodes>
          <leafValues>-0.10642384 0.23426147</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.057749867</internalNodes>
          <leafValues>-0.1568422 0.15355332</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.013484044</internalNodes>
          <leafValues>-0.31321368 0.07578271</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.001260153</internalNodes>
          <leafValues>-0.23691852 0.101546206</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.0079584755</internalNodes>
          <leafValues>0.45314983 -0.050552554</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.0045985254</internalNodes>
          <leafValues>0.10172283 -0.24117377</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.00046837563</internalNodes>
          <leafValues>0.35568607 -0.06697064</leafValues></_>
        <_>
          <internalNodes>0 -1 81 5.9509206e-05</internalNodes>
          <leafValues>0.17542277 -0.1296181</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.014243801</internalNodes>
          <leafValues>0.033667836 -0.70766157</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.0005546155</internalNodes>
          <leafValues>0.34510547 -0.06907309</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00970719</internalNodes>
          <leafValues>-0.48687413 0.046979457</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.0009224223</internalNodes>
          <leafValues>0.14293699 -0.15766253</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.012240376</internalNodes>
          <leafValues>-0.14067411 0.17430474</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0048389104</internalNodes>
          <leafValues>-0.35365444 0.06520975</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 -0.00042717528</internalNodes>
          <leafValues>0.25478706 -0.090251476</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.17154</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 362 0.11866455</internalNodes>
          <leafValues>-0.29986283 0.3973257</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0013718414</internalNodes>
          <leafValues>0.15423866 -0.41860408</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.019772656</internalNodes>
          <leafValues>-0.3376627 0.15037191</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.004426821</internalNodes>
          <leafValues>-0.34407985 0.16151148</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.020946203</internalNodes>
          <leafValues>-0.15001774 0.26664993</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.012080973</internalNodes>
          <leafValues>-0.5220806 -0.01063185</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.007850924</internalNodes>
          <leafValues>-0.14085257 0.21415828</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.0003706537</internalNodes>
          <leafValues>-0.1378271 0.24033737</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.004646125</internalNodes>
          <leafValues>-0.13746642 0.22883846</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.0017544839</internalNodes>
          <leafValues>0.18647005 -0.14495903</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.038907003</internalNodes>
          <leafValues>0.2594749 -0.11710467</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.018560667</internalNodes>
          <leafValues>0.04704762 -0.7852144</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.003648823</internalNodes>
          <leafValues>-0.28551924 0.08165121</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -5.9569942e-05</internalNodes>
          <leafValues>0.14390884 -0.16831571</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.0059188027</internalNodes>
          <leafValues>0.062122375 -0.40286896</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.0059865233</internalNodes>
          <leafValues>-0.45378366 0.05481279</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.00021463717</internalNodes>
          <leafValues>0.23107085 -0.09595678</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.020659007</internalNodes>
          <leafValues>0.24524915 -0.09412146</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.0011401384</internalNodes>
          <leafValues>-0.14339763 0.16358067</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.006566152</internalNodes>
          <leafValues>-0.6749679 0.043478284</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.007889643</internalNodes>
          <leafValues>0.038849443 -0.4693344</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 0.00809749</internalNodes>
          <leafValues>0.034181952 -0.5463435</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.00037503825</internalNodes>
          <leafValues>-0.07315911 0.29253176</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.003579657</internalNodes>
          <leafValues>-0.7060636 0.027521867</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.02461712</internalNodes>
          <leafValues>0.2729257 -0.07543795</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.023839194</internalNodes>
          <leafValues>-0.112632334 0.25864184</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.40243554</internalNodes>
          <leafValues>0.7407803 -0.025641983</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.043534096</internalNodes>
          <leafValues>-0.09737455 0.21638598</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0013180227</internalNodes>
          <leafValues>0.11584887 -0.1876409</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.21239355</internalNodes>
          <leafValues>0.42056945 -0.058644757</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.02535363</internalNodes>
          <leafValues>0.3067424 -0.082740545</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.09558564</internalNodes>
          <leafValues>-0.028669138 0.7664327</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.0036699693</internalNodes>
          <leafValues>0.06487349 -0.37757584</leafValues></_>
        <_>
          <internalNodes>0 -1 233 8.413154e-05</internalNodes>
          <leafValues>-0.13125639 0.15388402</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.006984499</internalNodes>
          <leafValues>0.03266888 -0.65500736</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.02601092</internalNodes>
          <leafValues>-0.06577557 0.29631108</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.037166007</internalNodes>
          <leafValues>0.3947759 -0.050405692</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.00061486533</internalNodes>
          <leafValues>0.1286971 -0.14760648</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.006769179</internalNodes>
          <leafValues>0.026902018 -0.63412225</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.00040433838</internalNodes>
          <leafValues>-0.075834185 0.25232223</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.0065270513</internalNodes>
          <leafValues>-0.7055652 0.028105915</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.0052596927</internalNodes>
          <leafValues>-0.07907834 0.23946325</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 0.0028318793</internalNodes>
          <leafValues>0.0437845 -0.4074576</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.00038583446</internalNodes>
          <leafValues>0.27555847 -0.066491105</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.0071926825</internalNodes>
          <leafValues>0.035626777 -0.5108321</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.012047678</internalNodes>
          <leafValues>0.31989607 -0.059199896</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.009222935</internalNodes>
          <leafValues>-0.12941337 0.14346242</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0054243435</internalNodes>
          <leafValues>0.24383335 -0.08252836</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.002848851</internalNodes>
          <leafValues>-0.595463 0.032908626</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.004010149</internalNodes>
          <leafValues>-0.58925265 0.026058013</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.0002528769</internalNodes>
          <leafValues>0.19950664 -0.09397167</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0018427984</internalNodes>
          <leafValues>0.0749824 -0.24569362</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.004069354</internalNodes>
          <leafValues>-0.23630509 0.07552504</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.16098173</internalNodes>
          <leafValues>0.42146996 -0.043066062</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.0045329365</internalNodes>
          <leafValues>0.039977532 -0.49635133</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.028553594</internalNodes>
          <leafValues>0.31553102 -0.058114275</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.00029039773</internalNodes>
          <leafValues>-0.11743644 0.16218631</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.035213456</internalNodes>
          <leafValues>-0.08687789 0.2430026</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.000880243</internalNodes>
          <leafValues>0.096879125 -0.22415927</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.029990528</internalNodes>
          <leafValues>-0.10672415 0.19229667</leafValues></_>
        <_>
          <internalNodes>0 -1 956 0.008907537</internalNodes>
          <leafValues>0.037434634 -0.57842445</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.0002868487</internalNodes>
          <leafValues>0.24859713 -0.08399018</leafValues></_>
        <_>
          <internalNodes>0 -1 816 0.003988456</internalNodes>
          <leafValues>0.035681956 -0.551195</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.10061614</internalNodes>
          <leafValues>0.24633428 -0.07505107</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>59</maxWeakCount>
      <stageThreshold>-1.1102284</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 44 0.3212244</internalNodes>
          <leafValues>-0.31461924 0.40681925</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.013881933</internalNodes>
          <leafValues>0.2784995 -0.28048036</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.045584284</internalNodes>
          <leafValues>-0.1304757 0.39496106</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.29035425</internalNodes>
          <leafValues>0.38486105 -0.14441389</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.008201875</internalNodes>
          <leafValues>-0.4498611 0.08306268</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.2433779</internalNodes>
          <leafValues>-0.029590407 0.79563373</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.02002187</internalNodes>
          <leafValues>-0.114090346 0.26862207</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.005427366</internalNodes>
          <leafValues>0.06907532 -0.4660031</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0027498165</internalNodes>
          <leafValues>-0.35840517 0.078578286</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.0022722792</internalNodes>
          <leafValues>0.13053748 -0.2198342</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.007046081</internalNodes>
          <leafValues>0.09296875 -0.21484128</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.0066971276</internalNodes>
          <leafValues>0.26135096 -0.10554431</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.0115017835</internalNodes>
          <leafValues>0.26600912 -0.08984011</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.043554507</internalNodes>
          <leafValues>-0.08278506 0.3112335</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.0065953513</internalNodes>
          <leafValues>-0.2589396 0.10118992</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.061605424</internalNodes>
          <leafValues>-0.039383106 0.66148454</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.025278961</internalNodes>
          <leafValues>0.29284734 -0.06460046</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.002906255</internalNodes>
          <leafValues>0.08900863 -0.2289778</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.021984458</internalNodes>
          <leafValues>0.44096678 -0.056584124</leafValues></_>
        <_>
          <internalNodes>0 -1 936 -0.003486548</internalNodes>
          <leafValues>-0.4519798 0.046233907</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.004443211</internalNodes>
          <leafValues>-0.13643222 0.14874454</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.0057617836</internalNodes>
          <leafValues>0.0463826 -0.40167543</leafValues></_>
        <_>
          <internalNodes>0 -1 527 0.031032272</internalNodes>
          <leafValues>0.049038563 -0.34684128</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.014769418</internalNodes>
          <leafValues>-0.35376275 0.051389053</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0037874242</internalNodes>
          <leafValues>-0.75684834 0.022337737</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.04032693</internalNodes>
          <leafValues>0.033647384 -0.48353824</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 0.0026676827</internalNodes>
          <leafValues>0.031376302 -0.5116796</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.00027719996</internalNodes>
          <leafValues>0.22035296 -0.087926604</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 0.0042502973</internalNodes>
          <leafValues>0.032429546 -0.58668596</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 0.00037099267</internalNodes>
          <leafValues>-0.07972538 0.24231116</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0029629539</internalNodes>
          <leafValues>-0.45037273 0.039118443</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.018899053</internalNodes>
          <leafValues>0.17052807 -0.100114435</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.03683194</internalNodes>
          <leafValues>-0.04206459 0.48824316</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.0037516123</internalNodes>
          <leafValues>-0.19050235 0.10859045</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.012423772</internalNodes>
          <leafValues>0.39268616 -0.049318206</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.5997994</internalNodes>
          <leafValues>0.63459253 -0.024245685</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 0.0018463642</internalNodes>
          <leafValues>0.10949204 -0.16627237</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.04321041</internalNodes>
          <leafValues>-0.06512987 0.2877295</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 2.7972359e-05</internalNodes>
          <leafValues>-0.12357477 0.13922438</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.34531268</internalNodes>
          <leafValues>-0.02392034 0.86087495</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.005565494</internalNodes>
          <leafValues>0.06336761 -0.3625973</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.25029165</internalNodes>
          <leafValues>-0.53028303 0.032417618</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.001559916</internalNodes>
          <leafValues>-0.15172106 0.12920971</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.0039557274</internalNodes>
          <leafValues>0.11160366 -0.18451864</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.023893923</internalNodes>
          <leafValues>-0.08564493 0.22430353</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.08276279</internalNodes>
          <leafValues>0.64605045 -0.027904676</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.31429735</internalNodes>
          <leafValues>0.1077081 -0.1943935</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 0.0049455846</internalNodes>
          <leafValues>-0.12176652 0.16791873</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.011937965</internalNodes>
          <leafValues>-0.12646043 0.15497072</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.002552601</internalNodes>
          <leafValues>-0.59082985 0.032646127</leafValues></_>
        <_>
          <internalNodes>0 -1 984 0.0026716026</internalNodes>
          <leafValues>0.024881503 -0.67954296</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0050814827</internalNodes>
          <leafValues>-0.07783032 0.24463338</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.008437417</internalNodes>
          <leafValues>0.20627452 -0.097193286</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.009302562</internalNodes>
          <leafValues>-0.38789275 0.05121743</leafValues></_>
        <_>
          <internalNodes>0 -1 778 0.003920586</internalNodes>
          <leafValues>0.022131106 -0.72390264</leafValues></_>
        <_>
          <internalNodes>0 -1 777 0.00045009475</internalNodes>
          <leafValues>-0.082443476 0.21839584</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.004784733</internalNodes>
          <leafValues>-0.61012983 0.030149845</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.012012621</internalNodes>
          <leafValues>0.023451159 -0.6286539</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.023433244</internalNodes>
          <leafValues>0.22189309 -0.07731281</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>72</maxWeakCount>
      <stageThreshold>-1.2501857</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 499 -0.09719443</internalNodes>
          <leafValues>0.32834706 -0.37161502</leafValues></_>
        <_>
          <internalNodes>0 -1 982 0.034547567</internalNodes>
          <leafValues>-0.31567243 0.25710428</leafValues></_>
        <_>
          <internalNodes>0 -1 186 0.010034722</internalNodes>
          <leafValues>-0.22216098 0.17673364</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0060785217</internalNodes>
          <leafValues>-0.18565014 0.1877815</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.011043609</internalNodes>
          <leafValues>0.43059918 -0.04473918</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.007738866</internalNodes>
          <leafValues>0.038362525 -0.49295723</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0052660853</internalNodes>
          <leafValues>-0.44995877 0.06647697</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.010762341</internalNodes>
          <leafValues>0.14489962 -0.1729594</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.03390895</internalNodes>
          <leafValues>0.4984466 -0.06719005</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.02606418</internalNodes>
          <leafValues>0.21993916 -0.11069748</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.0066619255</internalNodes>
          <leafValues>0.0055055637 -0.7544609</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.00030755956</internalNodes>
          <leafValues>0.12052897 -0.17556448</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.016200233</internalNodes>
          <leafValues>-0.18162867 0.16532956</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.0456699</internalNodes>
          <leafValues>-0.11779415 0.20657665</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.07298699</internalNodes>
          <leafValues>-0.039816692 0.45421737</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.0026813932</internalNodes>
          <leafValues>-0.24458739 0.09380079</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.006513641</internalNodes>
          <leafValues>-0.49979082 0.038214453</leafValues></_>
        <_>
          <internalNodes>0 -1 935 0.00033343356</internalNodes>
          <leafValues>-0.082162134 0.2630911</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.011150276</internalNodes>
          <leafValues>-0.7889866 0.029297141</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.017393067</internalNodes>
          <leafValues>-0.49609143 0.037197348</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.0038616543</internalNodes>
          <leafValues>0.11609978 -0.1832052</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.0001561933</internalNodes>
          <leafValues>0.12965852 -0.15601175</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0071537094</internalNodes>
          <leafValues>-0.5570216 0.035962515</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -0.024105854</internalNodes>
          <leafValues>-0.24844004 0.082001984</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.009645704</internalNodes>
          <leafValues>-0.72940433 0.024839526</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.02964105</internalNodes>
          <leafValues>-0.069203205 0.30320013</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.003165971</internalNodes>
          <leafValues>0.19697236 -0.10024002</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.0007234197</internalNodes>
          <leafValues>0.15107603 -0.15103249</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0041014096</internalNodes>
          <leafValues>0.03124664 -0.5596863</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.006669493</internalNodes>
          <leafValues>0.18671785 -0.12030433</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.00034116744</internalNodes>
          <leafValues>-0.084135465 0.22836004</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.0066982503</internalNodes>
          <leafValues>-0.619537 0.036789</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00058213144</internalNodes>
          <leafValues>0.36878276 -0.05501634</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.008304656</internalNodes>
          <leafValues>-0.7867117 0.025971659</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.0072016744</internalNodes>
          <leafValues>0.029384105 -0.5241396</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.3073339</internalNodes>
          <leafValues>-0.04259913 0.46850714</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.04430107</internalNodes>
          <leafValues>-0.093604304 0.19587623</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.00043979927</internalNodes>
          <leafValues>0.19450621 -0.10542505</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 -0.005625115</internalNodes>
          <leafValues>-0.6194887 0.033797212</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.007556779</internalNodes>
          <leafValues>0.021082317 -0.6644339</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.0003835201</internalNodes>
          <leafValues>-0.07487033 0.25721648</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.006458151</internalNodes>
          <leafValues>-0.87556654 0.022553977</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.15740553</internalNodes>
          <leafValues>-0.034721516 0.6353282</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.00837687</internalNodes>
          <leafValues>0.03993632 -0.5211773</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0004690698</internalNodes>
          <leafValues>0.2644585 -0.070026934</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -0.0075400127</internalNodes>
          <leafValues>-0.6375342 0.028138164</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.0040180255</internalNodes>
          <leafValues>-0.87988937 0.015954275</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.0037753382</internalNodes>
          <leafValues>0.025687167 -0.548335</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.24438664</internalNodes>
          <leafValues>0.49566358 -0.0364131</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.00087688107</internalNodes>
          <leafValues>-0.107808135 0.1610646</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.00041069553</internalNodes>
          <leafValues>0.2407901 -0.06682567</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.007619638</internalNodes>
          <leafValues>-0.81625783 0.021005169</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.00030271197</internalNodes>
          <leafValues>0.1800438 -0.09173412</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.5464328</internalNodes>
          <leafValues>0.701771 -0.025099479</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.03352457</internalNodes>
          <leafValues>-0.111664236 0.17335682</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.019728161</internalNodes>
          <leafValues>0.23708385 -0.083713725</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.009386189</internalNodes>
          <leafValues>0.35646498 -0.057141997</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.026818153</internalNodes>
          <leafValues>-0.078940794 0.21151151</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.009438442</internalNodes>
          <leafValues>0.23551404 -0.080752574</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.007562765</internalNodes>
          <leafValues>0.05664983 -0.34590733</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.00821104</internalNodes>
          <leafValues>0.039471067 -0.4321421</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.0012530293</internalNodes>
          <leafValues>0.12550801 -0.13406116</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.011049954</internalNodes>
          <leafValues>-0.49460593 0.04078971</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 0.00047005783</internalNodes>
          <leafValues>-0.06177368 0.28196472</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.04503623</internalNodes>
          <leafValues>-0.11357484 0.14681026</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.06991861</internalNodes>
          <leafValues>0.8633748 -0.02259351</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.08074416</internalNodes>
          <leafValues>0.03180324 -0.65856504</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.005451095</internalNodes>
          <leafValues>0.029622016 -0.49714446</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.007012273</internalNodes>
          <leafValues>-0.2005181 0.08098251</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.07799574</internalNodes>
          <leafValues>0.36253896 -0.048955116</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.00050618814</internalNodes>
          <leafValues>0.2933912 -0.056891426</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.26716238</internalNodes>
          <leafValues>0.73115003 -0.022833712</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.1740999</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 592 0.05070146</internalNodes>
          <leafValues>-0.23937929 0.3761062</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.0062631443</internalNodes>
          <leafValues>0.16514353 -0.23682551</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.0010830389</internalNodes>
          <leafValues>0.15403478 -0.24995697</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.028398983</internalNodes>
          <leafValues>-0.0800745 0.40458745</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.00071069226</internalNodes>
          <leafValues>-0.16573685 0.15110019</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.00036232953</internalNodes>
          <leafValues>-0.102632 0.29354143</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.003671742</internalNodes>
          <leafValues>-0.085824534 0.28281635</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.0112510305</internalNodes>
          <leafValues>0.10062389 -0.25612742</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.015670631</internalNodes>
          <leafValues>-0.10676626 0.23329386</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.005127635</internalNodes>
          <leafValues>-0.5713644 0.04229059</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.003819583</internalNodes>
          <leafValues>-0.2934631 0.077519685</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.053480566</internalNodes>
          <leafValues>0.42054018 -0.05640093</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.0058822627</internalNodes>
          <leafValues>-0.064932495 0.2973205</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0011596167</internalNodes>
          <leafValues>0.1395853 -0.15642485</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.005528301</internalNodes>
          <leafValues>-0.114222385 0.17081828</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.007951513</internalNodes>
          <leafValues>0.13912211 -0.16629991</leafValues></_>
        <_>
          <internalNodes>0 -1 947 -0.004581119</internalNodes>
          <leafValues>-0.18127123 0.16962269</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.0049934806</internalNodes>
          <leafValues>0.050588645 -0.5506425</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.003989475</internalNodes>
          <leafValues>-0.24977243 0.07653913</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.008936944</internalNodes>
          <leafValues>0.029636458 -0.6818474</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0004908348</internalNodes>
          <leafValues>0.1250065 -0.15068206</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.019639857</internalNodes>
          <leafValues>0.22185272 -0.09960889</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.0003008506</internalNodes>
          <leafValues>-0.078599304 0.22437105</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.011781136</internalNodes>
          <leafValues>-0.056252733 0.30395323</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.011776064</internalNodes>
          <leafValues>-0.43740994 0.03599572</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.002296573</internalNodes>
          <leafValues>-0.31897554 0.050736763</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 0.00066095777</internalNodes>
          <leafValues>-0.08595067 0.19466545</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.009690066</internalNodes>
          <leafValues>-0.32375914 0.050451055</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.0041956</internalNodes>
          <leafValues>0.09962499 -0.20521493</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.03395469</internalNodes>
          <leafValues>0.7743099 -0.026108356</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 -0.011458475</internalNodes>
          <leafValues>-0.21550405 0.09866214</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00032200784</internalNodes>
          <leafValues>0.21264383 -0.0770245</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.056991696</internalNodes>
          <leafValues>-0.4195921 0.037801627</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.0019070186</internalNodes>
          <leafValues>-0.17887479 0.08613134</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.017427525</internalNodes>
          <leafValues>0.019209255 -0.7931969</leafValues></_>
        <_>
          <internalNodes>0 -1 845 0.0038562522</internalNodes>
          <leafValues>0.019587927 -0.6198352</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.001311582</internalNodes>
          <leafValues>-0.08807731 0.18757585</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.00044277433</internalNodes>
          <leafValues>-0.054125886 0.27282798</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 0.004604136</internalNodes>
          <leafValues>0.04815919 -0.3222137</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 0.00028142563</internalNodes>
          <leafValues>-0.07096476 0.21746364</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.0064362325</internalNodes>
          <leafValues>-0.29673347 0.053411763</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 0.0043412847</internalNodes>
          <leafValues>0.04050843 -0.35833895</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0014390986</internalNodes>
          <leafValues>0.07144833 -0.22363038</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0004297687</internalNodes>
          <leafValues>0.2870827 -0.06093268</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.0051693087</internalNodes>
          <leafValues>-0.30054313 0.05280198</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.000901554</internalNodes>
          <leafValues>0.1214176 -0.12645426</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.361516</internalNodes>
          <leafValues>0.5450408 -0.03450903</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.0019176315</internalNodes>
          <leafValues>-0.31817088 0.05076294</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -5.9117083e-05</internalNodes>
          <leafValues>0.1945274 -0.08030865</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.024513425</internalNodes>
          <leafValues>-0.12667824 0.13885063</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.005026874</internalNodes>
          <leafValues>0.02327546 -0.5870079</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -0.10571095</internalNodes>
          <leafValues>0.7679183 -0.020082902</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.01284383</internalNodes>
          <leafValues>0.16193439 -0.08454447</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.007407468</internalNodes>
          <leafValues>-0.103469886 0.16348636</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -4.5358276e-05</internalNodes>
          <leafValues>0.19712968 -0.0956182</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.013575605</internalNodes>
          <leafValues>-0.045384567 0.3516008</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.024686947</internalNodes>
          <leafValues>0.24809822 -0.0666988</leafValues></_>
        <_>
          <internalNodes>0 -1 648 0.008062553</internalNodes>
          <leafValues>0.023749318 -0.69626456</leafValues></_>
        <_>
          <internalNodes>0 -1 0 -0.0035620027</internalNodes>
          <leafValues>-0.9690792 0.011221094</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.0063245865</internalNodes>
          <leafValues>-0.2627937 0.05101557</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.00020831238</internalNodes>
          <leafValues>-0.1182759 0.12850314</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.012969011</internalNodes>
          <leafValues>-0.10826988 0.15638506</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.33406305</internalNodes>
          <leafValues>0.7853553 -0.0248789</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 -0.00035145084</internalNodes>
          <leafValues>0.22917049 -0.06652625</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 0.0023792079</internalNodes>
          <leafValues>0.043606356 -0.39050475</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.039274458</internalNodes>
          <leafValues>-0.05162277 0.3344408</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 0.0066321194</internalNodes>
          <leafValues>0.024576956 -0.83777374</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.0005381007</internalNodes>
          <leafValues>0.26221666 -0.06145212</leafValues></_>
        <_>
          <internalNodes>0 -1 641 0.0037745265</internalNodes>
          <leafValues>0.040129412 -0.38632163</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 0.008467171</internalNodes>
          <leafValues>0.014281928 -0.8282088</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.0064121163</internalNodes>
          <leafValues>0.02204211 -0.53372973</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 -0.008655393</internalNodes>
          <leafValues>0.31415942 -0.06387423</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.00702334</internalNodes>
          <leafValues>-0.52836376 0.02529032</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 -0.00041539676</internalNodes>
          <leafValues>0.23537844 -0.0600284</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.000526582</internalNodes>
          <leafValues>0.110259354 -0.12605523</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.016045421</internalNodes>
          <leafValues>-0.23756577 0.07380969</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -8.670996e-05</internalNodes>
          <leafValues>0.07269381 -0.18995331</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -4.709077e-05</internalNodes>
          <leafValues>-0.09821718 0.18840103</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.00040233292</internalNodes>
          <leafValues>0.22103426 -0.06894235</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 0.0007716941</internalNodes>
          <leafValues>0.09813652 -0.1514949</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>92</maxWeakCount>
      <stageThreshold>-1.0922858</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 0.21146937</internalNodes>
          <leafValues>-0.3031088 0.2546209</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.0037094888</internalNodes>
          <leafValues>0.15879393 -0.2835722</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.010919673</internalNodes>
          <leafValues>0.18723883 -0.1621548</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.0072582373</internalNodes>
          <leafValues>-0.32437977 0.12899417</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.017802116</internalNodes>
          <leafValues>-0.19853206 0.13544257</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.0052317902</internalNodes>
          <leafValues>-0.59157926 -0.012287149</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0020920103</internalNodes>
          <leafValues>0.16921146 -0.13379171</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.0380412</internalNodes>
          <leafValues>0.31739408 -0.096637845</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0030382504</internalNodes>
          <leafValues>-0.1292462 0.15530723</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.0059940433</internalNodes>
          <leafValues>-0.39359605 0.041923545</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.0061047995</internalNodes>
          <leafValues>0.15915339 -0.1302663</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.007319657</internalNodes>
          <leafValues>0.19885884 -0.09614964</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.013207069</internalNodes>
          <leafValues>0.24458283 -0.06432741</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.024253476</internalNodes>
          <leafValues>-0.5365015 0.024417205</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.005275038</internalNodes>
          <leafValues>-0.26287466 0.06360511</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.033217896</internalNodes>
          <leafValues>-0.22324862 0.07641385</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.00041973413</internalNodes>
          <leafValues>0.25771984 -0.07753181</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.00018987425</internalNodes>
          <leafValues>-0.082596585 0.20488381</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0026321036</internalNodes>
          <leafValues>-0.49157897 0.028009484</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.033158544</internalNodes>
          <leafValues>-0.1056461 0.15257946</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.0009168254</internalNodes>
          <leafValues>0.07992954 -0.24030448</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.021537645</internalNodes>
          <leafValues>0.39879322 -0.052751616</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.00023245571</internalNodes>
          <leafValues>-0.11333105 0.14805295</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.022099322</internalNodes>
          <leafValues>-0.08130169 0.20305076</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.012313442</internalNodes>
          <leafValues>0.021465225 -0.72036517</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.009421246</internalNodes>
          <leafValues>0.022541143 -0.6477067</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.0010175793</internalNodes>
          <leafValues>-0.14456274 0.109734364</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.3482294</internalNodes>
          <leafValues>0.036277335 -0.41601488</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.006293592</internalNodes>
          <leafValues>-0.4844974 0.034146763</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 -0.0040288903</internalNodes>
          <leafValues>-0.24109362 0.063625656</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.22714984</internalNodes>
          <leafValues>0.65449923 -0.030631335</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 0.00040326544</internalNodes>
          <leafValues>-0.062463064 0.26338544</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 0.0033315914</internalNodes>
          <leafValues>0.03962009 -0.41010374</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.004364621</internalNodes>
          <leafValues>0.023811528 -0.6100259</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.48704514</internalNodes>
          <leafValues>0.7011608 -0.024071943</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.00023890712</internalNodes>
          <leafValues>-0.068995096 0.19714999</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.15940535</internalNodes>
          <leafValues>-0.05756048 0.24695955</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 0.00660826</internalNodes>
          <leafValues>-0.09847904 0.1624455</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 0.0004330041</internalNodes>
          <leafValues>-0.073352545 0.22340424</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.016192917</internalNodes>
          <leafValues>0.021751884 -0.75060934</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.006493578</internalNodes>
          <leafValues>-0.47955337 0.024935208</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.0005512118</internalNodes>
          <leafValues>0.10772262 -0.12776856</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.006489127</internalNodes>
          <leafValues>0.26937616 -0.067288995</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.19107705</internalNodes>
          <leafValues>-0.9281853 0.021042574</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.018724743</internalNodes>
          <leafValues>0.038302805 -0.34377986</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.179308</internalNodes>
          <leafValues>-0.020098973 0.8363005</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.01188208</internalNodes>
          <leafValues>-0.073017865 0.19661228</leafValues></_>
        <_>
          <internalNodes>0 -1 955 0.004696273</internalNodes>
          <leafValues>0.03194592 -0.483104</leafValues></_>
        <_>
          <internalNodes>0 -1 786 0.0031420586</internalNodes>
          <leafValues>0.049867373 -0.2816659</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.00040439435</internalNodes>
          <leafValues>0.23969236 -0.06677047</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.009741813</internalNodes>
          <leafValues>-0.56347406 0.029895762</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.008370737</internalNodes>
          <leafValues>0.034745604 -0.36094669</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 0.0004891943</internalNodes>
          <leafValues>-0.05051855 0.27007818</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.002959601</internalNodes>
          <leafValues>0.023569217 -0.6130084</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.00036916693</internalNodes>
          <leafValues>-0.062129762 0.21652631</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.0045354757</internalNodes>
          <leafValues>-0.69601893 0.020294705</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.00037218857</internalNodes>
          <leafValues>0.088966355 -0.14519545</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.022617705</internalNodes>
          <leafValues>-0.08910424 0.14714052</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0024808706</internalNodes>
          <leafValues>-0.56589687 0.024497928</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.0003596311</internalNodes>
          <leafValues>0.18433553 -0.07583702</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.010410131</internalNodes>
          <leafValues>0.020305343 -0.5883693</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.03713002</internalNodes>
          <leafValues>0.24817647 -0.05203031</leafValues></_>
        <_>
          <internalNodes>0 -1 514 -0.009815436</internalNodes>
          <leafValues>-0.83253145 0.016369345</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.009868111</internalNodes>
          <leafValues>0.2100613 -0.065621905</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.00046098547</internalNodes>
          <leafValues>0.2438751 -0.04998669</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.0043504117</internalNodes>
          <leafValues>0.020521179 -0.641947</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0049104327</internalNodes>
          <leafValues>-0.2572407 0.047777496</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.0009901256</internalNodes>
          <leafValues>0.08540668 -0.1701186</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.0031057505</internalNodes>
          <leafValues>-0.68283653 0.01731361</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.009869773</internalNodes>
          <leafValues>-0.08064695 0.16108413</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.01723867</internalNodes>
          <leafValues>-0.065959916 0.24107985</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.000108793836</internalNodes>
          <leafValues>0.16555029 -0.08714609</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.003018619</internalNodes>
          <leafValues>-0.13919781 0.09768337</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.002834355</internalNodes>
          <leafValues>0.031807322 -0.39916864</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.0057096006</internalNodes>
          <leafValues>0.28943786 -0.049233545</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.009962944</internalNodes>
          <leafValues>-0.11597773 0.13070819</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.011057481</internalNodes>
          <leafValues>0.027187023 -0.51501244</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.0048157666</internalNodes>
          <leafValues>0.17206238 -0.07841422</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.00817121</internalNodes>
          <leafValues>-0.6535446 0.022064656</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.0005152384</internalNodes>
          <leafValues>0.26594162 -0.051840533</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.014424487</internalNodes>
          <leafValues>-0.22718307 0.063204214</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 0.00012463977</internalNodes>
          <leafValues>0.11726368 -0.12450947</leafValues></_>
        <_>
          <internalNodes>0 -1 761 0.008951801</internalNodes>
          <leafValues>0.016201254 -0.7631955</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.011462957</internalNodes>
          <leafValues>-0.9101723 0.010280761</leafValues></_>
        <_>
          <internalNodes>0 -1 657 0.012838917</internalNodes>
          <leafValues>-0.05723244 0.24912581</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0004311289</internalNodes>
          <leafValues>-0.1377053 0.11202807</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.02159525</internalNodes>
          <leafValues>0.012712207 -0.83480895</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.00054366246</internalNodes>
          <leafValues>0.2572675 -0.05148051</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.0093537755</internalNodes>
          <leafValues>0.025848867 -0.51968175</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.022756636</internalNodes>
          <leafValues>-0.30474085 0.03950768</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.0016622149</internalNodes>
          <leafValues>0.01737255 -0.64085</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.0011744085</internalNodes>
          <leafValues>0.13310933 -0.097016655</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1427957</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 976 0.123630755</internalNodes>
          <leafValues>-0.28092173 0.20373027</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.005558206</internalNodes>
          <leafValues>0.14936143 -0.30799296</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.010575198</internalNodes>
          <leafValues>-0.09874587 0.29036647</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.005214857</internalNodes>
          <leafValues>0.06567977 -0.3838843</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.021172758</internalNodes>
          <leafValues>0.26126343 -0.08082764</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.00087474415</internalNodes>
          <leafValues>0.113888286 -0.17164092</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.13586298</internalNodes>
          <leafValues>-0.013701376 0.6418988</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.001256119</internalNodes>
          <leafValues>0.11182733 -0.18649994</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.021606728</internalNodes>
          <leafValues>0.44012266 -0.081858695</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.015616852</internalNodes>
          <leafValues>0.24230227 -0.072127655</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.00036850065</internalNodes>
          <leafValues>0.22272223 -0.10642655</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.013699453</internalNodes>
          <leafValues>-0.5351649 0.042889424</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.91436434</internalNodes>
          <leafValues>-0.7218234 0.033672128</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.0009041459</internalNodes>
          <leafValues>0.07814391 -0.18793483</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.0059574973</internalNodes>
          <leafValues>-0.27011374 0.065242656</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.091733724</internalNodes>
          <leafValues>0.86853474 -0.018242154</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.036576938</internalNodes>
          <leafValues>-0.07637153 0.20721203</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.27266446</internalNodes>
          <leafValues>0.7288476 -0.025591645</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.00052806514</internalNodes>
          <leafValues>-0.049427137 0.33181584</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.15064919</internalNodes>
          <leafValues>-0.35434893 0.055423737</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.009704143</internalNodes>
          <leafValues>-0.35612023 0.037587356</leafValues></_>
        <_>
          <internalNodes>0 -1 931 -0.0042439597</internalNodes>
          <leafValues>-0.38423964 0.040251452</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.0006376881</internalNodes>
          <leafValues>-0.0507034 0.37738082</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.00042350474</internalNodes>
          <leafValues>0.13658646 -0.11461134</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 0.003966449</internalNodes>
          <leafValues>0.026019162 -0.43731385</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -0.040613003</internalNodes>
          <leafValues>0.32656255 -0.048439316</leafValues></_>
        <_>
          <internalNodes>0 -1 974 -0.024714265</internalNodes>
          <leafValues>-0.2738378 0.06354922</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 0.0021452815</internalNodes>
          <leafValues>0.07511659 -0.18899086</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.00031948715</internalNodes>
          <leafValues>0.22602166 -0.0639224</leafValues></_>
        <_>
          <internalNodes>0 -1 635 0.016229957</internalNodes>
          <leafValues>0.03396598 -0.4604278</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.0021089702</internalNodes>
          <leafValues>-0.07695959 0.18183249</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0073315</internalNodes>
          <leafValues>0.02775296 -0.60067105</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.010102834</internalNodes>
          <leafValues>-0.06855356 0.225181</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.029469958</internalNodes>
          <leafValues>-0.13737272 0.11317255</leafValues></_>
        <_>
          <internalNodes>0 -1 660 8.071042e-05</internalNodes>
          <leafValues>-0.118435405 0.13814187</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 -0.0033135957</internalNodes>
          <leafValues>-0.25267598 0.057472043</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.010110252</internalNodes>
          <leafValues>0.22691661 -0.07043632</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.01850507</internalNodes>
          <leafValues>-0.056698266 0.2668005</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.009745644</internalNodes>
          <leafValues>0.06263115 -0.22862355</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.24365586</internalNodes>
          <leafValues>0.544573 -0.028095359</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.002025778</internalNodes>
          <leafValues>-0.2495591 0.06179522</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.00509414</internalNodes>
          <leafValues>-0.5758461 0.02327094</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.00041063392</internalNodes>
          <leafValues>-0.065853916 0.21455002</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.20467424</internalNodes>
          <leafValues>-0.022704322 0.55434674</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.017376639</internalNodes>
          <leafValues>0.01587171 -0.8305772</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 0.0100431815</internalNodes>
          <leafValues>0.015313944 -0.77465916</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.0004663777</internalNodes>
          <leafValues>0.24447718 -0.055876773</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.002310115</internalNodes>
          <leafValues>0.03711397 -0.38870305</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.57199454</internalNodes>
          <leafValues>0.5162731 -0.028895838</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.7389264</internalNodes>
          <leafValues>-0.4001785 0.04065995</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.0035400235</internalNodes>
          <leafValues>0.028110182 -0.48177987</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.00018383985</internalNodes>
          <leafValues>0.19587687 -0.07092303</leafValues></_>
        <_>
          <internalNodes>0 -1 925 0.017924309</internalNodes>
          <leafValues>0.034273304 -0.4324023</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.002570304</internalNodes>
          <leafValues>0.04931597 -0.2576283</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.24787435</internalNodes>
          <leafValues>0.29297277 -0.053450584</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00033737774</internalNodes>
          <leafValues>0.25813863 -0.06134172</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.0006373562</internalNodes>
          <leafValues>0.114918634 -0.12478627</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.02470666</internalNodes>
          <leafValues>0.33420816 -0.040752467</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.017253032</internalNodes>
          <leafValues>0.061469834 -0.23506236</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.15821108</internalNodes>
          <leafValues>0.6046859 -0.027837636</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.0037343039</internalNodes>
          <leafValues>-0.20423399 0.06858294</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.009723336</internalNodes>
          <leafValues>-0.08504579 0.16907613</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.31928658</internalNodes>
          <leafValues>-0.017352201 0.815556</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.0114571545</internalNodes>
          <leafValues>-0.76945996 0.024467519</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.004391927</internalNodes>
          <leafValues>0.079996005 -0.16718182</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.016501892</internalNodes>
          <leafValues>-0.07122162 0.21415725</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.00945469</internalNodes>
          <leafValues>0.18263385 -0.09688724</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.0056775096</internalNodes>
          <leafValues>-0.81175965 0.018465964</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.003518227</internalNodes>
          <leafValues>-0.41970786 0.027702639</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -8.990501e-05</internalNodes>
          <leafValues>0.12075457 -0.15569906</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.0056340536</internalNodes>
          <leafValues>0.20474932 -0.076696806</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.00055003003</internalNodes>
          <leafValues>-0.049687956 0.2705641</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0031991513</internalNodes>
          <leafValues>-0.2877384 0.049883373</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.011540921</internalNodes>
          <leafValues>-0.058577176 0.24014635</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.00404066</internalNodes>
          <leafValues>-0.25619817 0.05531291</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.024236817</internalNodes>
          <leafValues>0.02351248 -0.5594271</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.0026643707</internalNodes>
          <leafValues>-0.08544135 0.17098129</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.15919372</internalNodes>
          <leafValues>0.78234816 -0.02082368</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.0048692925</internalNodes>
          <leafValues>0.042795397 -0.37876102</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.0004331565</internalNodes>
          <leafValues>0.24427363 -0.055483866</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.025549954</internalNodes>
          <leafValues>-0.7495434 0.018905688</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00024868012</internalNodes>
          <leafValues>0.18812406 -0.06800552</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0031430763</internalNodes>
          <leafValues>-0.25893983 0.050769858</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.0050872355</internalNodes>
          <leafValues>0.025778143 -0.44205612</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.00069479714</internalNodes>
          <leafValues>-0.042770714 0.31372848</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.0067263143</internalNodes>
          <leafValues>-0.7010438 0.020340161</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 0.0044591823</internalNodes>
          <leafValues>0.023122137 -0.45824578</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 -0.00075017626</internalNodes>
          <leafValues>0.23496626 -0.056426343</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.30873114</internalNodes>
          <leafValues>-0.023320748 0.5739777</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.008937782</internalNodes>
          <leafValues>0.14896987 -0.091769375</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.065463364</internalNodes>
          <leafValues>0.4223621 -0.035498105</leafValues></_>
        <_>
          <internalNodes>0 -1 987 0.0011424222</internalNodes>
          <leafValues>-0.16055186 0.08455373</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.00878563</internalNodes>
          <leafValues>0.014550881 -0.830759</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.00053273037</internalNodes>
          <leafValues>0.2130815 -0.061912615</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.0026396208</internalNodes>
          <leafValues>0.02443452 -0.5335425</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.026434302</internalNodes>
          <leafValues>0.2704333 -0.04837998</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.0026975723</internalNodes>
          <leafValues>-0.40630463 0.03295897</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.00031641466</internalNodes>
          <leafValues>-0.063025914 0.21787338</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 0.0031389846</internalNodes>
          <leafValues>0.018428316 -0.77518886</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 0.027387012</internalNodes>
          <leafValues>-0.029171366 0.5183153</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0966083</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 835 0.025711488</internalNodes>
          <leafValues>-0.30454206 0.1824435</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0056808004</internalNodes>
          <leafValues>0.15122399 -0.2300603</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.014534528</internalNodes>
          <leafValues>-0.3355735 0.07307812</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.0020008697</internalNodes>
          <leafValues>0.14629139 -0.20885244</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.018494338</internalNodes>
          <leafValues>0.3460452 -0.092155136</leafValues></_>
        <_>
          <internalNodes>0 -1 687 0.014677809</internalNodes>
          <leafValues>-0.15312615 0.19215786</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.018071461</internalNodes>
          <leafValues>-0.091435015 0.23808496</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.00019016594</internalNodes>
          <leafValues>-0.17429289 0.13118558</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.008415056</internalNodes>
          <leafValues>-0.19989215 0.11732367</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.03983238</internalNodes>
          <leafValues>0.45296052 -0.0667564</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.0011164024</internalNodes>
          <leafValues>-0.078263186 0.19634983</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.0026643467</internalNodes>
          <leafValues>0.05885656 -0.23246266</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.012602655</internalNodes>
          <leafValues>-0.53005666 0.03667344</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.002917875</internalNodes>
          <leafValues>-0.1708255 0.092028394</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.00510439</internalNodes>
          <leafValues>0.047809638 -0.39877492</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.00041592517</internalNodes>
          <leafValues>0.26001865 -0.06767885</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.0037689763</internalNodes>
          <leafValues>0.21410608 -0.07826818</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.00045884267</internalNodes>
          <leafValues>-0.06891391 0.28614312</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.00039959655</internalNodes>
          <leafValues>0.08352741 -0.19168429</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.0032924288</internalNodes>
          <leafValues>-0.39333895 0.032454718</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.019383136</internalNodes>
          <leafValues>-0.36715832 0.03960524</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.00019646146</internalNodes>
          <leafValues>0.16570064 -0.09838008</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.0036137295</internalNodes>
          <leafValues>-0.13488747 0.123443626</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.0036850073</internalNodes>
          <leafValues>-0.40049508 0.034423456</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.0003250778</internalNodes>
          <leafValues>0.23108624 -0.06595023</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 0.0030589118</internalNodes>
          <leafValues>0.04541453 -0.34356254</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.00039233943</internalNodes>
          <leafValues>-0.063028306 0.23910327</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 -0.005844226</internalNodes>
          <leafValues>-0.64639413 0.025040265</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.0033053155</internalNodes>
          <leafValues>0.025313858 -0.5007133</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.014310077</internalNodes>
          <leafValues>-0.052371413 0.2777164</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.0023955908</internalNodes>
          <leafValues>0.16131318 -0.08165345</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.109443694</internalNodes>
          <leafValues>0.26106915 -0.062115863</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.0066995737</internalNodes>
          <leafValues>-0.60492355 0.020421831</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.0034160104</internalNodes>
          <leafValues>-0.61933 0.0182049</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 -0.00069698365</internalNodes>
          <leafValues>0.33695397 -0.042720225</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.007962132</internalNodes>
          <leafValues>-0.2232131 0.06072653</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.0102982605</internalNodes>
          <leafValues>0.0123904 -0.7968898</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 0.00018442074</internalNodes>
          <leafValues>-0.086277544 0.15485537</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.03072678</internalNodes>
          <leafValues>-0.15392593 0.08757425</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.01236359</internalNodes>
          <leafValues>0.3786084 -0.043607865</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0062446864</internalNodes>
          <leafValues>-0.13597631 0.0945129</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.00042695203</internalNodes>
          <leafValues>0.08060463 -0.19571258</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.05592388</internalNodes>
          <leafValues>0.47626022 -0.038495835</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.0015249054</internalNodes>
          <leafValues>0.088837884 -0.15970191</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.026116243</internalNodes>
          <leafValues>-0.060835574 0.21681675</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.00036473345</internalNodes>
          <leafValues>0.070620194 -0.19326892</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.0005388956</internalNodes>
          <leafValues>-0.051855735 0.26014528</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.60341585</internalNodes>
          <leafValues>0.5785021 -0.02219539</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 0.018471817</internalNodes>
          <leafValues>0.01876096 -0.94232905</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.070707686</internalNodes>
          <leafValues>0.30738455 -0.050133616</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.031510636</internalNodes>
          <leafValues>-0.059243597 0.22028354</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.0028108289</internalNodes>
          <leafValues>0.027194837 -0.5760825</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 -0.0040946403</internalNodes>
          <leafValues>-0.20447196 0.06265912</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.004419696</internalNodes>
          <leafValues>-0.61944294 0.017553024</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.0005063717</internalNodes>
          <leafValues>0.20918414 -0.06552597</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.0058299797</internalNodes>
          <leafValues>0.020562403 -0.69448143</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.00080183224</internalNodes>
          <leafValues>0.070334 -0.1693455</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.0043136096</internalNodes>
          <leafValues>-0.12447846 0.123272076</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.00047923485</internalNodes>
          <leafValues>0.22916867 -0.054564986</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.024994664</internalNodes>
          <leafValues>0.20641693 -0.06127088</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.0036019704</internalNodes>
          <leafValues>-0.38144708 0.03401894</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.011959598</internalNodes>
          <leafValues>0.14710386 -0.09365944</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.10512316</internalNodes>
          <leafValues>0.09124842 -0.15220094</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.04205756</internalNodes>
          <leafValues>0.2923792 -0.039803647</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.0024672602</internalNodes>
          <leafValues>-0.68732905 0.018623902</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.022017643</internalNodes>
          <leafValues>0.8195938 -0.017209135</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.0068345126</internalNodes>
          <leafValues>-0.04919478 0.22300941</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.52032435</internalNodes>
          <leafValues>0.60141647 -0.020879095</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.007556746</internalNodes>
          <leafValues>-0.88586557 0.013863971</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.0007065778</internalNodes>
          <leafValues>-0.036462106 0.356705</leafValues></_>
        <_>
          <internalNodes>0 -1 628 0.0040827873</internalNodes>
          <leafValues>0.03117806 -0.40255547</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.10897197</internalNodes>
          <leafValues>0.47653183 -0.026847385</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.004971954</internalNodes>
          <leafValues>-0.2982243 0.03753304</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.001408027</internalNodes>
          <leafValues>0.11180193 -0.10428493</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.301242</internalNodes>
          <leafValues>0.031635173 -0.3875325</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.11798249</internalNodes>
          <leafValues>-0.08911444 0.16797084</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.0039355326</internalNodes>
          <leafValues>-0.16659531 0.079781234</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.0007191191</internalNodes>
          <leafValues>-0.051888924 0.24294372</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.0007077153</internalNodes>
          <leafValues>0.1947698 -0.06692977</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.003571052</internalNodes>
          <leafValues>-0.34218743 0.039079465</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.0037096743</internalNodes>
          <leafValues>0.013746455 -0.7178457</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.6035643</internalNodes>
          <leafValues>-0.015424962 0.9200154</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.006994389</internalNodes>
          <leafValues>0.13818285 -0.08588334</leafValues></_>
        <_>
          <internalNodes>0 -1 459 3.72328e-05</internalNodes>
          <leafValues>-0.10482645 0.12109645</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.1797027</internalNodes>
          <leafValues>0.8548692 -0.0134913875</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.015135195</internalNodes>
          <leafValues>0.020009905 -0.8051903</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.008631919</internalNodes>
          <leafValues>0.01195864 -0.7116916</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.00051658513</internalNodes>
          <leafValues>-0.043567657 0.27613303</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.0038095573</internalNodes>
          <leafValues>0.015406206 -0.8477824</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.0057320558</internalNodes>
          <leafValues>-0.6601555 0.013280998</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.016153798</internalNodes>
          <leafValues>-0.055621482 0.22560209</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0012692409</internalNodes>
          <leafValues>0.16807753 -0.083097145</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.00041384043</internalNodes>
          <leafValues>-0.050034188 0.23588924</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.11407361</internalNodes>
          <leafValues>-0.016058343 0.7596071</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.7034719</internalNodes>
          <leafValues>0.7925998 -0.010849645</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.0010124104</internalNodes>
          <leafValues>-0.20033278 0.06585073</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.009828359</internalNodes>
          <leafValues>-0.036119416 0.38135347</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.0049867453</internalNodes>
          <leafValues>0.03292891 -0.4196065</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.0007783806</internalNodes>
          <leafValues>0.20583625 -0.061893705</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.0050454466</internalNodes>
          <leafValues>-0.65841913 0.018972727</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0958681</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 468 0.13272667</internalNodes>
          <leafValues>-0.21386032 0.25867972</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.0032794294</internalNodes>
          <leafValues>0.12200938 -0.31751183</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.05269552</internalNodes>
          <leafValues>0.18316697 -0.13812138</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 -0.012543877</internalNodes>
          <leafValues>0.18661453 -0.11430987</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.00846672</internalNodes>
          <leafValues>-0.3033284 0.08956573</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.010595454</internalNodes>
          <leafValues>-0.014932272 -0.5071563</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.00033884408</internalNodes>
          <leafValues>0.25209033 -0.06809742</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.0002829778</internalNodes>
          <leafValues>-0.038315386 0.27646205</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 -0.006847642</internalNodes>
          <leafValues>-0.29995286 0.060326964</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.057259507</internalNodes>
          <leafValues>0.546957 -0.059653893</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.007343391</internalNodes>
          <leafValues>0.07567399 -0.3751412</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.010566426</internalNodes>
          <leafValues>-0.1376347 0.13842939</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.031448923</internalNodes>
          <leafValues>-0.07552227 0.24429068</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.0016162669</internalNodes>
          <leafValues>0.1194029 -0.1661979</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.011835156</internalNodes>
          <leafValues>0.1891862 -0.10805563</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.0024679545</internalNodes>
          <leafValues>-0.0759882 0.21657948</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.028950898</internalNodes>
          <leafValues>-0.17337412 0.097871035</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.00048641372</internalNodes>
          <leafValues>0.2872278 -0.05713232</leafValues></_>
        <_>
          <internalNodes>0 -1 960 0.0039969357</internalNodes>
          <leafValues>0.03573197 -0.6651782</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.008784186</internalNodes>
          <leafValues>-0.3411452 0.035699602</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.016307544</internalNodes>
          <leafValues>-0.09370392 0.15094662</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.027973056</internalNodes>
          <leafValues>0.29428983 -0.0531069</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.0017488454</internalNodes>
          <leafValues>0.19340806 -0.08296864</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.0017944565</internalNodes>
          <leafValues>0.06722625 -0.2346692</leafValues></_>
        <_>
          <internalNodes>0 -1 631 0.00050055387</internalNodes>
          <leafValues>-0.050840165 0.29872036</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.0032375855</internalNodes>
          <leafValues>-0.3687584 0.042654797</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.013877007</internalNodes>
          <leafValues>0.16060792 -0.09252747</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.0035304485</internalNodes>
          <leafValues>0.040849723 -0.33350924</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.00031081832</internalNodes>
          <leafValues>0.20872618 -0.0652683</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.0058798557</internalNodes>
          <leafValues>0.014295211 -0.76443386</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.009494862</internalNodes>
          <leafValues>-0.0724885 0.22835626</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.007599937</internalNodes>
          <leafValues>0.0846575 -0.18121861</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.028498162</internalNodes>
          <leafValues>0.40488562 -0.03726131</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0038252375</internalNodes>
          <leafValues>-0.5730588 0.024521403</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.010499775</internalNodes>
          <leafValues>-0.6905352 0.017876923</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.0015589555</internalNodes>
          <leafValues>-0.24450718 0.045451928</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.0005535625</internalNodes>
          <leafValues>-0.04860852 0.25483865</leafValues></_>
        <_>
          <internalNodes>0 -1 834 0.03096079</internalNodes>
          <leafValues>-0.044513106 0.28161424</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.005511977</internalNodes>
          <leafValues>-0.17886707 0.072693184</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.07673469</internalNodes>
          <leafValues>-0.027680047 0.54989266</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 0.00032366527</internalNodes>
          <leafValues>-0.15009798 0.085407756</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.00024380913</internalNodes>
          <leafValues>0.17794782 -0.07127457</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.006941582</internalNodes>
          <leafValues>-0.47208303 0.0278514</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.00041145767</internalNodes>
          <leafValues>-0.053872947 0.24468724</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.0011231183</internalNodes>
          <leafValues>0.077656746 -0.16829635</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.01578316</internalNodes>
          <leafValues>-0.0946291 0.14903103</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.6160155</internalNodes>
          <leafValues>0.052354243 -0.28753528</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.17006248</internalNodes>
          <leafValues>0.6778036 -0.02102362</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.0035775611</internalNodes>
          <leafValues>-0.47716382 0.030972172</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.19855194</internalNodes>
          <leafValues>0.695998 -0.021400033</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.009997435</internalNodes>
          <leafValues>-0.08585831 0.14828044</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.020060543</internalNodes>
          <leafValues>0.018117178 -0.73176026</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.00024612434</internalNodes>
          <leafValues>0.08140673 -0.15923391</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.004649993</internalNodes>
          <leafValues>0.021585703 -0.50540984</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.006463092</internalNodes>
          <leafValues>-0.50945777 0.021553634</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.00027768407</internalNodes>
          <leafValues>-0.06700715 0.17983997</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.018155811</internalNodes>
          <leafValues>-0.07252414 0.15910938</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.021631274</internalNodes>
          <leafValues>0.034255482 -0.40993607</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.010870714</internalNodes>
          <leafValues>-0.05870973 0.21006083</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.0007215451</internalNodes>
          <leafValues>-0.13467315 0.12430256</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0048108874</internalNodes>
          <leafValues>-0.13699733 0.0942711</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.009599702</internalNodes>
          <leafValues>0.33593857 -0.044194564</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.00054243277</internalNodes>
          <leafValues>-0.035678916 0.30386227</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.0022484595</internalNodes>
          <leafValues>0.036297657 -0.3541615</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.005919024</internalNodes>
          <leafValues>0.017441627 -0.6221953</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.003000148</internalNodes>
          <leafValues>0.05067813 -0.21920778</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.000733756</internalNodes>
          <leafValues>0.32380757 -0.034191508</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.4162888</internalNodes>
          <leafValues>0.37231973 -0.03167517</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 -0.0010357162</internalNodes>
          <leafValues>-0.09683436 0.13209301</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.0028755656</internalNodes>
          <leafValues>0.029169286 -0.4561306</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 0.0015839526</internalNodes>
          <leafValues>-0.06545111 0.19461003</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.0062285773</internalNodes>
          <leafValues>0.047757477 -0.28379786</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.004159124</internalNodes>
          <leafValues>0.19668213 -0.06655195</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.024561893</internalNodes>
          <leafValues>-0.051122725 0.24935657</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.022275694</internalNodes>
          <leafValues>-0.57231706 0.0254527</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 -0.00837823</internalNodes>
          <leafValues>0.16836071 -0.08456869</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.14219764</internalNodes>
          <leafValues>0.79755497 -0.020330207</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.0014060296</internalNodes>
          <leafValues>0.21976967 -0.05232311</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.0049860664</internalNodes>
          <leafValues>0.021750346 -0.64254135</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 0.008905759</internalNodes>
          <leafValues>0.013888678 -0.71071345</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.00057403324</internalNodes>
          <leafValues>-0.07892615 0.15070988</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.3777963</internalNodes>
          <leafValues>-0.012129562 0.8951661</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.03947389</internalNodes>
          <leafValues>0.028594797 -0.5916455</leafValues></_>
        <_>
          <internalNodes>0 -1 625 0.061273366</internalNodes>
          <leafValues>-0.035689857 0.47286516</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 0.003133012</internalNodes>
          <leafValues>0.026000341 -0.5102886</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.005515262</internalNodes>
          <leafValues>-0.24227303 0.047900073</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.00048019597</internalNodes>
          <leafValues>0.26262954 -0.049429253</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00079098134</internalNodes>
          <leafValues>0.1538766 -0.074443445</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.01956556</internalNodes>
          <leafValues>-0.05042368 0.24122481</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.09225683</internalNodes>
          <leafValues>0.20866528 -0.054084297</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.0054467586</internalNodes>
          <leafValues>-0.27458912 0.04779418</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.014289847</internalNodes>
          <leafValues>-0.051404748 0.24409206</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.028017852</internalNodes>
          <leafValues>0.022167785 -0.5229186</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.0030328305</internalNodes>
          <leafValues>-0.3318984 0.032235585</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.0563114</internalNodes>
          <leafValues>0.68388456 -0.018525947</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0011916102</internalNodes>
          <leafValues>0.16370375 -0.06317321</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.032344412</internalNodes>
          <leafValues>-0.0697806 0.1853823</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.041214272</internalNodes>
          <leafValues>0.7141417 -0.015938519</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.0004374794</internalNodes>
          <leafValues>0.08040404 -0.15095587</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.0050156037</internalNodes>
          <leafValues>-0.37751082 0.027308973</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1121709</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1083 0.085022815</internalNodes>
          <leafValues>-0.23525721 0.19168954</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.0013820252</internalNodes>
          <leafValues>0.17354417 -0.20271784</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.010205156</internalNodes>
          <leafValues>0.104427144 -0.22920491</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.16026503</internalNodes>
          <leafValues>-0.0074564684 0.5933787</leafValues></_>
        <_>
          <internalNodes>0 -1 867 0.005734776</internalNodes>
          <leafValues>0.050815243 -0.37117207</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.025956975</internalNodes>
          <leafValues>0.1871123 -0.1123147</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.021330826</internalNodes>
          <leafValues>-0.1001866 0.24965757</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.011269265</internalNodes>
          <leafValues>0.001723529 -0.5930882</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.015499621</internalNodes>
          <leafValues>-0.08274243 0.18800724</leafValues></_>
        <_>
          <internalNodes>0 -1 572 0.009912837</internalNodes>
          <leafValues>-0.10234714 0.241678</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.014119117</internalNodes>
          <leafValues>-0.038843933 0.31663388</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.00071355165</internalNodes>
          <leafValues>-0.10107555 0.16351086</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.0030074255</internalNodes>
          <leafValues>-0.37362942 0.036621902</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00046700914</internalNodes>
          <leafValues>0.1985724 -0.07358737</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.0020530173</internalNodes>
          <leafValues>-0.38805568 0.045348696</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.05981202</internalNodes>
          <leafValues>0.8026672 -0.020659078</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.017710824</internalNodes>
          <leafValues>0.18642782 -0.070926115</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.00040437555</internalNodes>
          <leafValues>0.07473049 -0.2032115</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.000558181</internalNodes>
          <leafValues>-0.052252173 0.29045007</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.006709231</internalNodes>
          <leafValues>-0.014574346 0.73131883</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.0031439867</internalNodes>
          <leafValues>0.04320382 -0.3451425</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.06262832</internalNodes>
          <leafValues>-0.062370267 0.21167198</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.0045221327</internalNodes>
          <leafValues>0.034415275 -0.3942767</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.00046041442</internalNodes>
          <leafValues>0.27673438 -0.05155621</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.022845445</internalNodes>
          <leafValues>-0.09655438 0.13508457</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.026333325</internalNodes>
          <leafValues>0.31264082 -0.047349524</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.019071124</internalNodes>
          <leafValues>-0.18330781 0.075074516</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.00024682173</internalNodes>
          <leafValues>-0.09180164 0.1626054</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.0032169514</internalNodes>
          <leafValues>-0.43815163 0.026881672</leafValues></_>
        <_>
          <internalNodes>0 -1 911 0.04722888</internalNodes>
          <leafValues>-0.074486405 0.16608618</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.55828595</internalNodes>
          <leafValues>0.7726468 -0.018342158</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.005217399</internalNodes>
          <leafValues>-0.4328688 0.03507942</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.20443344</internalNodes>
          <leafValues>-0.0332425 0.52713424</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.12647837</internalNodes>
          <leafValues>-0.17231819 0.08642062</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.0017733016</internalNodes>
          <leafValues>0.07022647 -0.24976486</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.34381896</internalNodes>
          <leafValues>-0.01940267 0.68778545</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.0005381843</internalNodes>
          <leafValues>-0.038670257 0.30207482</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.053198986</internalNodes>
          <leafValues>-0.040562686 0.32498676</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.026612466</internalNodes>
          <leafValues>-0.09439745 0.14379323</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.0106962705</internalNodes>
          <leafValues>0.019925704 -0.482243</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0002492596</internalNodes>
          <leafValues>0.13773766 -0.08628638</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.06736703</internalNodes>
          <leafValues>0.3989219 -0.031256236</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.0008423965</internalNodes>
          <leafValues>-0.17856358 0.075082526</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 0.0031473385</internalNodes>
          <leafValues>0.046892125 -0.2791637</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.00029423326</internalNodes>
          <leafValues>0.18530291 -0.068162516</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.008351885</internalNodes>
          <leafValues>0.017868647 -0.83474827</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.0042027426</internalNodes>
          <leafValues>0.018487347 -0.5026646</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0003981989</internalNodes>
          <leafValues>0.2393742 -0.052440867</leafValues></_>
        <_>
          <internalNodes>0 -1 988 0.0030280992</internalNodes>
          <leafValues>0.01785946 -0.64039654</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 0.00040263752</internalNodes>
          <leafValues>-0.058670394 0.21745373</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.14799285</internalNodes>
          <leafValues>0.2628828 -0.047110956</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.005908699</internalNodes>
          <leafValues>0.04426628 -0.28739607</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.010091509</internalNodes>
          <leafValues>0.2538102 -0.05185742</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.024880826</internalNodes>
          <leafValues>-0.07699303 0.1780298</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 -0.0004899431</internalNodes>
          <leafValues>0.26489085 -0.05275301</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.009925465</internalNodes>
          <leafValues>0.027083527 -0.5140101</leafValues></_>
        <_>
          <internalNodes>0 -1 900 0.0029656498</internalNodes>
          <leafValues>0.020783698 -0.52118033</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.008105824</internalNodes>
          <leafValues>0.22549698 -0.0554328</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 0.0046849595</internalNodes>
          <leafValues>-0.08716613 0.1471756</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.13288063</internalNodes>
          <leafValues>-0.52133346 0.024072703</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 -0.028745476</internalNodes>
          <leafValues>0.74884975 -0.022455433</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 0.026408438</internalNodes>
          <leafValues>-0.024319177 0.40099725</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 0.0032272534</internalNodes>
          <leafValues>0.069180585 -0.18763858</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.0024718652</internalNodes>
          <leafValues>0.034449514 -0.32524484</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.0008387845</internalNodes>
          <leafValues>-0.14480671 0.08553643</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.09053771</internalNodes>
          <leafValues>-0.012655098 0.81014365</leafValues></_>
        <_>
          <internalNodes>0 -1 964 -0.010404307</internalNodes>
          <leafValues>-0.77936715 0.020412248</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0036503156</internalNodes>
          <leafValues>0.009768152 -0.88622</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.00046303365</internalNodes>
          <leafValues>0.24339657 -0.053108774</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.0013369287</internalNodes>
          <leafValues>-0.20164883 0.058958452</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 0.00024611608</internalNodes>
          <leafValues>-0.06590478 0.18617892</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.0039461255</internalNodes>
          <leafValues>-0.06531972 0.19004782</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.2514457</internalNodes>
          <leafValues>0.016074639 -0.6842111</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 -0.0016152669</internalNodes>
          <leafValues>-0.3007901 0.03867199</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.023904596</internalNodes>
          <leafValues>-0.041250844 0.28363642</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.004468518</internalNodes>
          <leafValues>0.013965035 -0.73345923</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.00705206</internalNodes>
          <leafValues>-0.27791962 0.03837696</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.14538175</internalNodes>
          <leafValues>-0.24309193 0.04878296</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.0025723623</internalNodes>
          <leafValues>-0.10443626 0.108644515</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.0021185572</internalNodes>
          <leafValues>0.06320005 -0.19050488</leafValues></_>
        <_>
          <internalNodes>0 -1 673 0.0035722698</internalNodes>
          <leafValues>0.021813607 -0.50991005</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.00033802536</internalNodes>
          <leafValues>-0.060870975 0.20305331</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0019370897</internalNodes>
          <leafValues>0.017620984 -0.6566493</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.03708291</internalNodes>
          <leafValues>0.23804305 -0.05041653</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.0122753205</internalNodes>
          <leafValues>-0.052497 0.23066953</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.003818797</internalNodes>
          <leafValues>0.015676768 -0.801083</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.004913018</internalNodes>
          <leafValues>0.010360557 -0.77303666</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 0.0058303243</internalNodes>
          <leafValues>0.016796546 -0.56150264</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 0.0006908032</internalNodes>
          <leafValues>-0.04238545 0.2758305</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 -0.0038350192</internalNodes>
          <leafValues>-0.2813068 0.038117137</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.007685994</internalNodes>
          <leafValues>-0.5618986 0.018862315</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.00039140886</internalNodes>
          <leafValues>0.22580782 -0.049405683</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.002940423</internalNodes>
          <leafValues>-0.3100084 0.036048673</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.005503632</internalNodes>
          <leafValues>-0.48029393 0.020985616</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.00052975037</internalNodes>
          <leafValues>0.25919625 -0.043455247</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0041378234</internalNodes>
          <leafValues>-0.59606177 0.018587863</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.003147751</internalNodes>
          <leafValues>0.133443 -0.08177486</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.016204897</internalNodes>
          <leafValues>-0.06112443 0.22287582</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.0006168116</internalNodes>
          <leafValues>-0.17068453 0.06652872</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.020660738</internalNodes>
          <leafValues>0.12884912 -0.0956428</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-0.98278713</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 464 0.16844998</internalNodes>
          <leafValues>-0.15024304 0.34656742</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.014261369</internalNodes>
          <leafValues>0.15818186 -0.21054342</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.018385658</internalNodes>
          <leafValues>-0.17838015 0.117625766</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.00038030732</internalNodes>
          <leafValues>0.20233044 -0.112439536</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.0036046302</internalNodes>
          <leafValues>0.14058957 -0.13590765</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.004385707</internalNodes>
          <leafValues>-0.065915436 0.2759294</leafValues></_>
        <_>
          <internalNodes>0 -1 824 0.004927774</internalNodes>
          <leafValues>-0.10338175 0.26236588</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.016861876</internalNodes>
          <leafValues>0.23056835 -0.06919049</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.004400499</internalNodes>
          <leafValues>0.037767492 -0.48927492</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.1905989</internalNodes>
          <leafValues>0.0029726462 -0.51997286</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0128824245</internalNodes>
          <leafValues>0.29401073 -0.043980666</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0044782627</internalNodes>
          <leafValues>-0.2667224 0.0649122</leafValues></_>
        <_>
          <internalNodes>0 -1 818 0.0004893057</internalNodes>
          <leafValues>-0.057307534 0.2823834</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 -0.0049798265</internalNodes>
          <leafValues>-0.5708406 0.024783993</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.001988503</internalNodes>
          <leafValues>-0.12538631 0.11228813</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 0.005797905</internalNodes>
          <leafValues>0.04401121 -0.40001914</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.00021784619</internalNodes>
          <leafValues>0.06806817 -0.22227862</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 -0.00035259273</internalNodes>
          <leafValues>0.14544362 -0.11463509</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.08373843</internalNodes>
          <leafValues>-0.03460608 0.4695671</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.010604821</internalNodes>
          <leafValues>-0.07134185 0.2283259</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.00448164</internalNodes>
          <leafValues>0.026972849 -0.44269848</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.0005849176</internalNodes>
          <leafValues>-0.052818686 0.279637</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.014299934</internalNodes>
          <leafValues>-0.5401427 0.023049405</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.011122424</internalNodes>
          <leafValues>-0.21307102 0.056156483</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.00015792076</internalNodes>
          <leafValues>0.048182394 -0.25654835</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.04999347</internalNodes>
          <leafValues>-0.026865564 0.49455288</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.03626528</internalNodes>
          <leafValues>-0.30290735 0.04509272</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.3663757</internalNodes>
          <leafValues>0.023011955 -0.5585984</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.00061022624</internalNodes>
          <leafValues>0.05841429 -0.20373528</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.006629383</internalNodes>
          <leafValues>-0.7173955 0.012693707</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.37054926</internalNodes>
          <leafValues>0.62895286 -0.021201137</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.39839256</internalNodes>
          <leafValues>0.74628353 -0.009453373</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.00035899767</internalNodes>
          <leafValues>0.22324374 -0.049283046</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.008897137</internalNodes>
          <leafValues>0.19396017 -0.061280478</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.024278432</internalNodes>
          <leafValues>-0.060918193 0.27859905</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.08853117</internalNodes>
          <leafValues>-0.016616873 0.7233573</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.0038913554</internalNodes>
          <leafValues>0.04071667 -0.32741424</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.0007147727</internalNodes>
          <leafValues>0.35227686 -0.03820878</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.02033991</internalNodes>
          <leafValues>0.013041807 -0.9417828</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.0020998255</internalNodes>
          <leafValues>0.03958985 -0.26656064</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.00043683616</internalNodes>
          <leafValues>0.24084096 -0.048575293</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.011653774</internalNodes>
          <leafValues>-0.6438695 0.01935735</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.04697816</internalNodes>
          <leafValues>-0.073141456 0.17518613</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.06388727</internalNodes>
          <leafValues>-0.0330244 0.46178228</leafValues></_>
        <_>
          <internalNodes>0 -1 939 0.0053876843</internalNodes>
          <leafValues>0.023320062 -0.55881</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.00012469289</internalNodes>
          <leafValues>0.1406743 -0.08166816</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.40428516</internalNodes>
          <leafValues>0.5246784 -0.025836054</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.3812697</internalNodes>
          <leafValues>0.45379958 -0.02494953</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.0033662778</internalNodes>
          <leafValues>0.037835624 -0.30674383</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.00063993316</internalNodes>
          <leafValues>0.26765594 -0.044417232</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 0.006758716</internalNodes>
          <leafValues>0.01621112 -0.8105509</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -0.0030826395</internalNodes>
          <leafValues>-0.07528797 0.14934032</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 0.006660289</internalNodes>
          <leafValues>-0.06639174 0.18562357</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 0.0023657833</internalNodes>
          <leafValues>0.02426585 -0.43274167</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.00035005755</internalNodes>
          <leafValues>-0.054767862 0.2294675</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.0014318901</internalNodes>
          <leafValues>0.050773915 -0.20492332</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.0138435755</internalNodes>
          <leafValues>-0.081112206 0.15504624</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.00032166985</internalNodes>
          <leafValues>-0.13414906 0.09424804</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.008090679</internalNodes>
          <leafValues>-0.4732221 0.022615647</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.10897201</internalNodes>
          <leafValues>0.8527532 -0.015549091</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 -0.02382341</internalNodes>
          <leafValues>-0.53801405 0.02309803</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 0.004922077</internalNodes>
          <leafValues>0.0116183 -0.667418</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.077157244</internalNodes>
          <leafValues>0.4539384 -0.025136525</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.0005903512</internalNodes>
          <leafValues>0.1787552 -0.05726225</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 -0.0060593374</internalNodes>
          <leafValues>0.22840159 -0.045766577</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.010621754</internalNodes>
          <leafValues>0.023661727 -0.4805863</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 -0.0037390864</internalNodes>
          <leafValues>-0.61536324 0.014493502</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.009000821</internalNodes>
          <leafValues>0.18259619 -0.058579803</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.090870574</internalNodes>
          <leafValues>-0.12775856 0.09650414</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.0014397711</internalNodes>
          <leafValues>0.058684908 -0.21894966</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0073804082</internalNodes>
          <leafValues>-0.14498912 0.07229881</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.005624439</internalNodes>
          <leafValues>0.019387297 -0.5724537</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00784761</internalNodes>
          <leafValues>0.029728724 -0.33828977</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.018229552</internalNodes>
          <leafValues>-0.037481982 0.32881692</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.010502592</internalNodes>
          <leafValues>-0.08231429 0.16418445</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.017069072</internalNodes>
          <leafValues>0.22370599 -0.056126755</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.01512824</internalNodes>
          <leafValues>0.031939995 -0.38239172</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.003974815</internalNodes>
          <leafValues>0.031955183 -0.38061285</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.005655795</internalNodes>
          <leafValues>0.1810828 -0.07729867</leafValues></_>
        <_>
          <internalNodes>0 -1 944 0.0005306444</internalNodes>
          <leafValues>-0.043014165 0.25612107</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.00031297293</internalNodes>
          <leafValues>0.057950146 -0.18520948</leafValues></_>
        <_>
          <internalNodes>0 -1 808 0.02211544</internalNodes>
          <leafValues>-0.07506844 0.16999939</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.010965662</internalNodes>
          <leafValues>0.36943388 -0.030659052</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.004683575</internalNodes>
          <leafValues>-0.35139582 0.037374474</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.016554343</internalNodes>
          <leafValues>-0.19510384 0.054306656</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.0056678103</internalNodes>
          <leafValues>0.17520478 -0.07079145</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 3.765503e-05</internalNodes>
          <leafValues>-0.09617808 0.11390191</leafValues></_>
        <_>
          <internalNodes>0 -1 846 0.0054783477</internalNodes>
          <leafValues>0.017508687 -0.55035025</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.0003823369</internalNodes>
          <leafValues>0.2045015 -0.052070923</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.00078533863</internalNodes>
          <leafValues>-0.18794611 0.05715394</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 0.035411693</internalNodes>
          <leafValues>0.018884324 -0.52723986</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.003925477</internalNodes>
          <leafValues>0.1917667 -0.05701986</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0290036</internalNodes>
          <leafValues>0.016382266 -0.6997321</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.0010900191</internalNodes>
          <leafValues>0.13311207 -0.08567086</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.011268774</internalNodes>
          <leafValues>0.18438958 -0.07579068</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 0.0056558168</internalNodes>
          <leafValues>-0.0624801 0.1727998</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 0.0018865664</internalNodes>
          <leafValues>0.081912056 -0.1391496</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.023004431</internalNodes>
          <leafValues>-0.13238238 0.091035165</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.0006727129</internalNodes>
          <leafValues>-0.12525682 0.106727794</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.004068142</internalNodes>
          <leafValues>0.020353844 -0.5756671</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0729103</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 314 -0.012450841</internalNodes>
          <leafValues>0.14177823 -0.24078712</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.014590703</internalNodes>
          <leafValues>0.17564039 -0.15512455</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.00042621733</internalNodes>
          <leafValues>0.101760395 -0.2344809</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.012865746</internalNodes>
          <leafValues>0.3232975 -0.042079587</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.015251027</internalNodes>
          <leafValues>-0.1539724 0.19552012</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.005608325</internalNodes>
          <leafValues>-0.25469926 0.052454147</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -0.0007794873</internalNodes>
          <leafValues>0.1588507 -0.11863311</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.01903613</internalNodes>
          <leafValues>-0.18520397 0.07441965</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.05045124</internalNodes>
          <leafValues>-0.03382183 0.27664173</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.00037683215</internalNodes>
          <leafValues>0.23191008 -0.09586001</leafValues></_>
        <_>
          <internalNodes>0 -1 940 0.00035648802</internalNodes>
          <leafValues>-0.049082745 0.26641417</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.0047388473</internalNodes>
          <leafValues>-0.5020754 0.022063207</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.023402436</internalNodes>
          <leafValues>-0.0737268 0.16097736</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.023298463</internalNodes>
          <leafValues>-0.34886116 0.030969609</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 0.0042706225</internalNodes>
          <leafValues>0.037171967 -0.37932906</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.0052536977</internalNodes>
          <leafValues>0.030303143 -0.42092133</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 0.00051073893</internalNodes>
          <leafValues>-0.049969077 0.27607268</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.004939234</internalNodes>
          <leafValues>-0.29531085 0.036353536</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.051856995</internalNodes>
          <leafValues>0.22208117 -0.056624163</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 -0.005937211</internalNodes>
          <leafValues>-0.23916899 0.062054683</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.029385548</internalNodes>
          <leafValues>0.23595168 -0.068921104</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.01709861</internalNodes>
          <leafValues>-0.050607085 0.2499401</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.018206805</internalNodes>
          <leafValues>0.17967731 -0.078986324</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.20366898</internalNodes>
          <leafValues>-0.017713675 0.77601427</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.00020582914</internalNodes>
          <leafValues>-0.08368311 0.15132095</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.0035279645</internalNodes>
          <leafValues>0.038630906 -0.32619137</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.10348214</internalNodes>
          <leafValues>0.15077798 -0.085875995</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.036028568</internalNodes>
          <leafValues>0.032939702 -0.4242613</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.00054780935</internalNodes>
          <leafValues>-0.065266535 0.18458174</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.020319201</internalNodes>
          <leafValues>0.013042059 -0.6780744</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.00049888954</internalNodes>
          <leafValues>-0.044606633 0.2573879</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0019316417</internalNodes>
          <leafValues>-0.36256212 0.03130831</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.045033462</internalNodes>
          <leafValues>-0.32282117 0.034587033</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.303814</internalNodes>
          <leafValues>0.6326173 -0.01762187</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.00024254827</internalNodes>
          <leafValues>0.09001901 -0.12806083</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.04382413</internalNodes>
          <leafValues>0.43909374 -0.026417026</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.021832028</internalNodes>
          <leafValues>0.16828702 -0.07393531</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.00054821256</internalNodes>
          <leafValues>0.28636444 -0.04315161</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0062262667</internalNodes>
          <leafValues>-0.26704076 0.04275502</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.23787165</internalNodes>
          <leafValues>0.762202 -0.01378672</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 -0.0055915904</internalNodes>
          <leafValues>-0.7632688 0.018202035</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.019709706</internalNodes>
          <leafValues>0.009350911 -0.7983121</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.28908676</internalNodes>
          <leafValues>-0.38560563 0.02506221</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.0034849818</internalNodes>
          <leafValues>-0.5073619 0.021631805</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.017521083</internalNodes>
          <leafValues>0.1476505 -0.07427785</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.032724537</internalNodes>
          <leafValues>-0.245226 0.044904348</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 -0.020968596</internalNodes>
          <leafValues>0.6712204 -0.017127387</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 0.011334916</internalNodes>
          <leafValues>-0.0747384 0.14094636</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.00038016733</internalNodes>
          <leafValues>0.20593528 -0.053948496</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.003685361</internalNodes>
          <leafValues>-0.011556592 0.7387792</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.017506557</internalNodes>
          <leafValues>0.18291523 -0.055080004</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.004438555</internalNodes>
          <leafValues>-0.29385787 0.03772478</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.2530282</internalNodes>
          <leafValues>0.7539582 -0.015596265</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.0063221534</internalNodes>
          <leafValues>-0.16953337 0.06515948</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.006157478</internalNodes>
          <leafValues>0.08060402 -0.15258642</leafValues></_>
        <_>
          <internalNodes>0 -1 35 0.0005193742</internalNodes>
          <leafValues>-0.049561877 0.24128985</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.0073160385</internalNodes>
          <leafValues>0.034266427 -0.33460295</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.00048193318</internalNodes>
          <leafValues>-0.0876782 0.13363893</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.029248241</internalNodes>
          <leafValues>-0.20644222 0.06410359</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.038687926</internalNodes>
          <leafValues>0.30217856 -0.045178656</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.006005227</internalNodes>
          <leafValues>-0.13877523 0.080761045</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.002587453</internalNodes>
          <leafValues>0.16838871 -0.07381747</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.15830356</internalNodes>
          <leafValues>-0.055890813 0.22055277</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 -0.0031357289</internalNodes>
          <leafValues>-0.47095415 0.02267881</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.00031984012</internalNodes>
          <leafValues>-0.057112906 0.18869236</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.007937513</internalNodes>
          <leafValues>-0.6330966 0.018624231</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0010538311</internalNodes>
          <leafValues>-0.20405933 0.048312344</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.00024049735</internalNodes>
          <leafValues>0.12179096 -0.09053094</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.00096354436</internalNodes>
          <leafValues>0.20508431 -0.059556495</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.012076084</internalNodes>
          <leafValues>0.050257087 -0.2175202</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 -0.0001426103</internalNodes>
          <leafValues>-0.08862869 0.1341054</leafValues></_>
        <_>
          <internalNodes>0 -1 929 0.0029282654</internalNodes>
          <leafValues>0.01795454 -0.71083635</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.047155105</internalNodes>
          <leafValues>0.53794664 -0.02507834</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.011261584</internalNodes>
          <leafValues>0.045583125 -0.26563555</leafValues></_>
        <_>
          <internalNodes>0 -1 760 0.33836395</internalNodes>
          <leafValues>-0.02037696 0.71952015</leafValues></_>
        <_>
          <internalNodes>0 -1 612 0.010476548</internalNodes>
          <leafValues>0.03591618 -0.38703275</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.01730547</internalNodes>
          <leafValues>0.71389586 -0.02082695</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.002463359</internalNodes>
          <leafValues>0.025540693 -0.5289096</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.05984301</internalNodes>
          <leafValues>-0.08474633 0.11796054</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0016909884</internalNodes>
          <leafValues>0.08133488 -0.1510701</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.0057347734</internalNodes>
          <leafValues>-0.04497373 0.26022923</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.00046431273</internalNodes>
          <leafValues>-0.075754344 0.14396</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.003973783</internalNodes>
          <leafValues>0.0143489195 -0.840196</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.0104568135</internalNodes>
          <leafValues>0.007900242 -0.89311767</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.008215224</internalNodes>
          <leafValues>-0.86587787 0.009152229</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.00048209692</internalNodes>
          <leafValues>-0.04495802 0.24362315</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.2674417</internalNodes>
          <leafValues>-0.98005164 0.009950865</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.0027223811</internalNodes>
          <leafValues>0.022633431 -0.40183052</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.0055340137</internalNodes>
          <leafValues>0.017671477 -0.56542975</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.004302535</internalNodes>
          <leafValues>0.011191937 -0.81275046</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.00097073085</internalNodes>
          <leafValues>-0.036884528 0.31556058</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 0.003918306</internalNodes>
          <leafValues>0.023047784 -0.477578</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.004703168</internalNodes>
          <leafValues>0.041111544 -0.24473414</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0071009183</internalNodes>
          <leafValues>-0.23079394 0.04924047</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.0062101902</internalNodes>
          <leafValues>-0.052065156 0.20523357</leafValues></_>
        <_>
          <internalNodes>0 -1 520 3.3237833e-05</internalNodes>
          <leafValues>-0.09341308 0.10533725</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.49634418</internalNodes>
          <leafValues>-0.33569926 0.02829297</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.00348128</internalNodes>
          <leafValues>0.04493329 -0.23977251</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.15268208</internalNodes>
          <leafValues>0.06938544 -0.15558839</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.18254259</internalNodes>
          <leafValues>0.01689248 -0.8213363</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0431496</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 414 0.2901216</internalNodes>
          <leafValues>-0.15743306 0.31454006</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.016838733</internalNodes>
          <leafValues>0.19452626 -0.106527545</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.0033381064</internalNodes>
          <leafValues>0.04108026 -0.20693755</leafValues></_>
        <_>
          <internalNodes>0 -1 916 0.01412555</internalNodes>
          <leafValues>-0.081599325 0.18466608</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0046333456</internalNodes>
          <leafValues>-0.37430635 0.050017517</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.0005275149</internalNodes>
          <leafValues>-0.045673076 0.27715972</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -3.38967e-05</internalNodes>
          <leafValues>0.15876482 -0.10564876</leafValues></_>
        <_>
          <internalNodes>0 -1 793 -0.00855797</internalNodes>
          <leafValues>-0.3974004 0.06271724</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 0.03692936</internalNodes>
          <leafValues>0.0048036994 -0.3742543</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 0.05157973</internalNodes>
          <leafValues>-0.06819982 0.20124905</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.00043597294</internalNodes>
          <leafValues>-0.07300164 0.2092282</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.008352326</internalNodes>
          <leafValues>0.33470505 -0.025219498</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.001990836</internalNodes>
          <leafValues>-0.08958782 0.15446599</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.007620734</internalNodes>
          <leafValues>-0.1973706 0.079144545</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.0017649214</internalNodes>
          <leafValues>0.08356646 -0.19122751</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.03676723</internalNodes>
          <leafValues>0.32171026 -0.06803578</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 0.02032346</internalNodes>
          <leafValues>-0.027463622 0.3217319</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 0.014475714</internalNodes>
          <leafValues>0.02068992 -0.61986387</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0050876215</internalNodes>
          <leafValues>-0.39866626 0.023354197</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.1695852</internalNodes>
          <leafValues>-0.0323683 0.42362267</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.004775607</internalNodes>
          <leafValues>0.028727226 -0.5294925</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.13429368</internalNodes>
          <leafValues>-0.29728302 0.033302855</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 -0.0002580003</internalNodes>
          <leafValues>0.18225567 -0.063749455</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 0.0077855424</internalNodes>
          <leafValues>0.031447403 -0.4089005</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 0.00045597192</internalNodes>
          <leafValues>-0.054966893 0.219908</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0053785555</internalNodes>
          <leafValues>0.015245521 -0.6535274</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.04777347</internalNodes>
          <leafValues>-0.027687388 0.41262427</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.51478016</internalNodes>
          <leafValues>0.34497982 -0.032119375</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.00030539517</internalNodes>
          <leafValues>0.19147982 -0.060789738</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.0031414512</internalNodes>
          <leafValues>0.050868914 -0.23127523</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.02308395</internalNodes>
          <leafValues>-0.029588867 0.51938134</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 0.0029730168</internalNodes>
          <leafValues>0.02117023 -0.58368796</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.78072</internalNodes>
          <leafValues>-0.9273223 0.010770231</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.00076889084</internalNodes>
          <leafValues>0.110683456 -0.095283404</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.005438881</internalNodes>
          <leafValues>-0.14506948 0.083358586</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.1338422</internalNodes>
          <leafValues>0.8223217 -0.014836108</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.008427201</internalNodes>
          <leafValues>-0.73827934 0.018155122</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.013100876</internalNodes>
          <leafValues>0.12183731 -0.08817166</leafValues></_>
        <_>
          <internalNodes>0 -1 822 0.0055938303</internalNodes>
          <leafValues>-0.062284496 0.22889031</leafValues></_>
        <_>
          <internalNodes>0 -1 819 0.0046881456</internalNodes>
          <leafValues>0.024585143 -0.5696616</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.0006148112</internalNodes>
          <leafValues>0.28155518 -0.044318806</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0022026887</internalNodes>
          <leafValues>0.040776692 -0.3297814</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.012155816</internalNodes>
          <leafValues>-0.10395982 0.14018397</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.017531957</internalNodes>
          <leafValues>0.1560171 -0.07911452</leafValues></_>
        <_>
          <internalNodes>0 -1 980 0.012812083</internalNodes>
          <leafValues>-0.037540365 0.31212965</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.0030084178</internalNodes>
          <leafValues>-0.26160136 0.040116962</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.46583402</internalNodes>
          <leafValues>0.03269668 -0.35598707</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.0005670113</internalNodes>
          <leafValues>-0.04540875 0.24296442</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.0035382682</internalNodes>
          <leafValues>-0.34171653 0.032169193</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 0.005403192</internalNodes>
          <leafValues>0.01712971 -0.5722747</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.0063967863</internalNodes>
          <leafValues>-0.47068635 0.019236006</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.0005663672</internalNodes>
          <leafValues>-0.039653447 0.27196896</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.01052454</internalNodes>
          <leafValues>0.20082381 -0.051373996</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.007170838</internalNodes>
          <leafValues>-0.08331742 0.12537146</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.009446122</internalNodes>
          <leafValues>-0.55419016 0.017498735</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0051543256</internalNodes>
          <leafValues>0.195582 -0.060042106</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.03188698</internalNodes>
          <leafValues>-0.047498647 0.23108308</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.0047445465</internalNodes>
          <leafValues>0.03394895 -0.35490373</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 0.0017260611</internalNodes>
          <leafValues>0.069617145 -0.1559383</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.011647733</internalNodes>
          <leafValues>-0.12848338 0.08314423</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.37942648</internalNodes>
          <leafValues>-0.022315904 0.5991971</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.06763041</internalNodes>
          <leafValues>-0.025937125 0.3534366</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.0006193195</internalNodes>
          <leafValues>0.23542465 -0.044625007</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0036100303</internalNodes>
          <leafValues>0.082249574 -0.123429626</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.004777331</internalNodes>
          <leafValues>-0.5004363 0.016969863</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.00035202957</internalNodes>
          <leafValues>-0.05602124 0.18024589</leafValues></_>
        <_>
          <internalNodes>0 -1 236 4.2412e-05</internalNodes>
          <leafValues>-0.09720459 0.10360192</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.0018759301</internalNodes>
          <leafValues>0.029534824 -0.3474486</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0021574409</internalNodes>
          <leafValues>-0.5472665 0.017264377</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.00026757427</internalNodes>
          <leafValues>-0.07616954 0.13176356</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 0.028084435</internalNodes>
          <leafValues>0.03322374 -0.30109978</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.08419809</internalNodes>
          <leafValues>0.035403498 -0.28585327</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0010346698</internalNodes>
          <leafValues>-0.21568823 0.049499154</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.004973298</internalNodes>
          <leafValues>0.16634406 -0.0707721</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.3341629</internalNodes>
          <leafValues>-0.22325616 0.056203354</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00310803</internalNodes>
          <leafValues>-0.21154875 0.05457218</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.048762877</internalNodes>
          <leafValues>0.01496894 -0.6129132</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.040070385</internalNodes>
          <leafValues>0.3251645 -0.035557374</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.022133935</internalNodes>
          <leafValues>0.025868189 -0.47043946</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.007001705</internalNodes>
          <leafValues>0.12146263 -0.089273155</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.0066696685</internalNodes>
          <leafValues>0.16059819 -0.0742329</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.0032567792</internalNodes>
          <leafValues>0.053937122 -0.2176383</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.00035274331</internalNodes>
          <leafValues>-0.06819055 0.16404852</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.0019410343</internalNodes>
          <leafValues>-0.270844 0.039454345</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.0067357193</internalNodes>
          <leafValues>0.013528096 -0.7007245</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.021588342</internalNodes>
          <leafValues>0.009190927 -0.85578597</leafValues></_>
        <_>
          <internalNodes>0 -1 915 0.01572471</internalNodes>
          <leafValues>-0.0957026 0.10281188</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 -0.0006825807</internalNodes>
          <leafValues>-0.08552714 0.14453536</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.03429143</internalNodes>
          <leafValues>-0.06109367 0.1720139</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.683599</internalNodes>
          <leafValues>0.025678905 -0.4289494</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.0004393654</internalNodes>
          <leafValues>-0.054274395 0.19639781</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.013250906</internalNodes>
          <leafValues>-0.062030636 0.17946903</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.0007115628</internalNodes>
          <leafValues>0.16837367 -0.07618198</leafValues></_>
        <_>
          <internalNodes>0 -1 738 0.030259473</internalNodes>
          <leafValues>-0.065458946 0.15867132</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.0015424866</internalNodes>
          <leafValues>0.06597418 -0.17312041</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.0021633338</internalNodes>
          <leafValues>-0.02753201 0.5112871</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.0035290257</internalNodes>
          <leafValues>0.019794878 -0.6580009</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.011720652</internalNodes>
          <leafValues>-0.06042541 0.16755871</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.23786858</internalNodes>
          <leafValues>0.7822187 -0.013401799</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.0022118855</internalNodes>
          <leafValues>-0.06501078 0.1539698</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects><_>0 0 1 3 -1.</_><_>0 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 1 8 -1.</_><_>0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 4 -1.</_><_>0 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 4 4 -1.</_><_>2 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 2 10 -1.</_><_>0 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 1 -1.</_><_>3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 6 3 -1.</_><_>3 0 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 3 8 -1.</_><_>0 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 1 -1.</_><_>4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 8 8 -1.</_><_>0 0 4 4 2.</_><_>4 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 10 1 -1.</_><_>5 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 1 -1.</_><_>6 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 14 -1.</_><_>0 0 6 7 2.</_><_>6 7 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 12 16 -1.</_><_>6 0 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 14 1 -1.</_><_>7 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 21 10 -1.</_><_>7 0 7 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 16 -1.</_><_>8 0 8 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 23 -1.</_><_>8 0 8 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 9 4 -1.</_><_>0 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 11 4 -1.</_><_>0 2 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 16 -1.</_><_>0 0 12 8 2.</_><_>12 8 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 16 10 -1.</_><_>0 5 16 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 21 15 -1.</_><_>0 5 21 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 21 24 -1.</_><_>0 12 21 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 23 3 -1.</_><_>0 1 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 23 9 -1.</_><_>0 3 23 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 0 24 24 -1.</_><_>0 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 6 -1.</_><_>0 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 1 10 -1.</_><_>0 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 4 2 -1.</_><_>0 1 2 1 2.</_><_>2 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 6 19 -1.</_><_>2 1 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 15 11 -1.</_><_>5 1 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 8 15 -1.</_><_>0 6 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 24 14 -1.</_><_>8 1 8 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 1 19 6 -1.</_><_>0 3 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 2 2 -1.</_><_>0 2 1 1 2.</_><_>1 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 1 -1.</_><_>2 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 4 4 -1.</_><_>0 2 2 2 2.</_><_>2 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 6 20 -1.</_><_>2 2 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 3 14 -1.</_><_>0 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 12 10 -1.</_><_>4 2 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 5 21 -1.</_><_>0 9 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 12 6 -1.</_><_>0 2 6 3 2.</_><_>6 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 8 -1.</_><_>8 2 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 14 -1.</_><_>8 2 8 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 12 12 -1.</_><_>0 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 6 -1.</_><_>0 4 24 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 2 24 21 -1.</_><_>0 9 24 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 9 -1.</_><_>1 3 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 6 -1.</_><_>0 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 10 -1.</_><_>0 8 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 2 21 -1.</_><_>0 10 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 3 6 -1.</_><_>0 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 18 -1.</_><_>4 3 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 12 12 -1.</_><_>0 3 6 6 2.</_><_>6 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 7 12 -1.</_><_>0 7 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 8 10 -1.</_><_>0 8 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 24 10 -1.</_><_>8 3 8 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 10 9 -1.</_><_>0 6 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 20 20 -1.</_><_>0 3 10 10 2.</_><_>10 13 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 3 23 20 -1.</_><_>0 13 23 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 3 -1.</_><_>1 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 4 3 -1.</_><_>2 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 2 12 -1.</_><_>0 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 6 5 -1.</_><_>3 4 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 12 9 -1.</_><_>4 4 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 8 20 -1.</_><_>0 4 4 10 2.</_><_>4 14 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 3 -1.</_><_>8 4 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 4 -1.</_><_>8 4 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 24 20 -1.</_><_>8 4 8 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 4 21 3 -1.</_><_>0 5 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 2 -1.</_><_>0 5 1 1 2.</_><_>1 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 2 12 -1.</_><_>0 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 11 -1.</_><_>2 5 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 9 11 -1.</_><_>3 5 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 12 15 -1.</_><_>4 5 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 6 12 -1.</_><_>0 9 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 7 12 -1.</_><_>0 11 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 24 1 -1.</_><_>12 5 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 5 18 18 -1.</_><_>0 11 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 1 -1.</_><_>1 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 2 -1.</_><_>1 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 1 6 -1.</_><_>0 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 5 -1.</_><_>1 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 8 -1.</_><_>1 6 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 2 10 -1.</_><_>1 6 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 9 10 -1.</_><_>3 6 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 14 -1.</_><_>3 6 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 6 6 -1.</_><_>0 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 10 9 -1.</_><_>0 9 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 24 18 -1.</_><_>0 6 12 9 2.</_><_>12 15 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 6 24 16 -1.</_><_>12 6 12 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 1 10 -1.</_><_>0 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 9 12 -1.</_><_>3 7 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 9 13 -1.</_><_>3 7 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 7 18 17 -1.</_><_>6 7 6 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 2 16 -1.</_><_>0 8 1 8 2.</_><_>1 16 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 6 8 -1.</_><_>3 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 9 15 -1.</_><_>3 8 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 14 6 -1.</_><_>0 8 7 3 2.</_><_>7 11 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 16 14 -1.</_><_>0 8 8 7 2.</_><_>8 15 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 24 16 -1.</_><_>0 8 12 8 2.</_><_>12 16 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 14 8 -1.</_><_>0 12 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 22 16 -1.</_><_>0 16 22 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 8 23 3 -1.</_><_>0 9 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 9 13 -1.</_><_>3 9 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 9 18 14 -1.</_><_>6 9 6 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 6 12 -1.</_><_>0 10 3 6 2.</_><_>3 16 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 8 10 -1.</_><_>0 10 4 5 2.</_><_>4 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 12 11 -1.</_><_>4 10 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 10 10 9 -1.</_><_>5 10 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 9 6 -1.</_><_>3 11 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 8 8 -1.</_><_>4 11 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 18 4 -1.</_><_>6 11 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 12 10 -1.</_><_>6 11 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 24 1 -1.</_><_>8 11 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 16 2 -1.</_><_>8 11 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 24 8 -1.</_><_>8 11 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 11 20 12 -1.</_><_>0 17 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 8 12 -1.</_><_>0 12 4 6 2.</_><_>4 18 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 18 2 -1.</_><_>6 12 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 24 11 -1.</_><_>8 12 8 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 12 22 12 -1.</_><_>0 18 22 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 2 4 -1.</_><_>0 13 1 2 2.</_><_>1 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 1 10 -1.</_><_>0 18 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 6 2 -1.</_><_>0 13 3 1 2.</_><_>3 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 9 8 -1.</_><_>3 13 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 10 8 -1.</_><_>0 13 5 4 2.</_><_>5 17 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 15 6 -1.</_><_>5 13 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 13 16 6 -1.</_><_>8 13 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 2 2 -1.</_><_>0 14 1 1 2.</_><_>1 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 3 2 -1.</_><_>1 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 8 1 -1.</_><_>4 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 12 6 -1.</_><_>0 14 6 3 2.</_><_>6 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 14 18 9 -1.</_><_>9 14 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 10 3 -1.</_><_>5 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 12 5 -1.</_><_>6 15 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 15 24 4 -1.</_><_>8 15 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 1 8 -1.</_><_>0 20 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 3 4 -1.</_><_>1 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 15 5 -1.</_><_>5 16 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 14 3 -1.</_><_>7 16 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 16 24 4 -1.</_><_>8 16 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 3 3 -1.</_><_>0 18 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 17 12 2 -1.</_><_>6 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 6 -1.</_><_>0 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 1 6 -1.</_><_>0 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 4 6 -1.</_><_>2 18 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 18 12 6 -1.</_><_>0 18 6 3 2.</_><_>6 21 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 2 5 -1.</_><_>1 19 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 19 6 5 -1.</_><_>2 19 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 1 2 -1.</_><_>0 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 1 4 -1.</_><_>0 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 20 6 4 -1.</_><_>3 20 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 21 4 3 -1.</_><_>2 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 2 2 -1.</_><_>1 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 6 2 -1.</_><_>3 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 9 2 -1.</_><_>3 22 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>0 22 8 2 -1.</_><_>4 22 4 2 2.</_></rects>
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
      <rects><_>1 0 9 20 -1.</_><_>4 0 3 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 6 -1.</_><_>1 0 6 3 2.</_><_>7 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 11 -1.</_><_>7 0 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 14 7 -1.</_><_>8 0 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 14 -1.</_><_>8 0 7 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 12 -1.</_><_>1 4 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 12 18 -1.</_><_>1 6 12 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 20 18 -1.</_><_>1 6 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 6 -1.</_><_>1 2 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 21 24 -1.</_><_>1 12 21 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 0 23 2 -1.</_><_>1 1 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 8 12 -1.</_><_>1 1 4 6 2.</_><_>5 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 14 6 -1.</_><_>1 1 7 3 2.</_><_>8 4 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 20 22 -1.</_><_>1 12 20 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 1 23 18 -1.</_><_>1 10 23 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 6 6 -1.</_><_>1 2 3 3 2.</_><_>4 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 12 22 -1.</_><_>5 2 4 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 2 20 20 -1.</_><_>1 12 20 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 6 10 -1.</_><_>1 3 3 5 2.</_><_>4 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 4 2 -1.</_><_>1 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 10 10 -1.</_><_>1 3 5 5 2.</_><_>6 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 3 20 14 -1.</_><_>1 10 20 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 2 10 -1.</_><_>1 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 9 6 -1.</_><_>4 4 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 8 9 -1.</_><_>1 7 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 20 18 -1.</_><_>1 10 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 21 3 -1.</_><_>1 5 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 4 21 12 -1.</_><_>1 10 21 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 4 6 -1.</_><_>3 5 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 10 14 -1.</_><_>1 5 5 7 2.</_><_>6 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 12 14 -1.</_><_>1 5 6 7 2.</_><_>7 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 12 16 -1.</_><_>1 5 6 8 2.</_><_>7 13 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 21 10 -1.</_><_>8 5 7 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 5 16 10 -1.</_><_>1 5 8 5 2.</_><_>9 10 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 3 10 -1.</_><_>1 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 21 4 -1.</_><_>8 6 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 7 18 -1.</_><_>1 12 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 6 21 11 -1.</_><_>8 6 7 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 10 8 -1.</_><_>1 7 5 4 2.</_><_>6 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 12 3 -1.</_><_>7 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 7 18 6 -1.</_><_>1 7 9 3 2.</_><_>10 10 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 1 16 -1.</_><_>1 16 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 6 1 -1.</_><_>3 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 8 2 10 -1.</_><_>1 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 2 2 -1.</_><_>2 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 9 7 6 -1.</_><_>1 12 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 6 9 -1.</_><_>4 10 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 21 4 -1.</_><_>8 10 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 10 8 6 -1.</_><_>1 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 19 4 -1.</_><_>1 13 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 11 22 9 -1.</_><_>1 14 22 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 3 1 -1.</_><_>2 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 2 4 -1.</_><_>1 12 1 2 2.</_><_>2 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 12 9 9 -1.</_><_>4 12 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 6 3 -1.</_><_>3 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 8 6 -1.</_><_>1 13 4 3 2.</_><_>5 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 13 12 6 -1.</_><_>5 13 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 14 3 9 -1.</_><_>2 14 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 6 6 -1.</_><_>1 15 3 3 2.</_><_>4 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 8 6 -1.</_><_>1 15 4 3 2.</_><_>5 18 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 12 7 -1.</_><_>5 15 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 12 8 -1.</_><_>1 15 6 4 2.</_><_>7 19 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 15 8 3 -1.</_><_>1 16 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 3 5 -1.</_><_>2 16 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 16 18 8 -1.</_><_>7 16 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 10 6 -1.</_><_>1 17 5 3 2.</_><_>6 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 17 18 6 -1.</_><_>7 17 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 19 2 2 -1.</_><_>1 19 1 1 2.</_><_>2 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 19 9 5 -1.</_><_>4 19 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 1 4 -1.</_><_>1 22 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 3 4 -1.</_><_>1 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 20 8 4 -1.</_><_>1 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 21 2 2 -1.</_><_>1 21 1 1 2.</_><_>2 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 4 2 -1.</_><_>3 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>1 22 3 2 -1.</_><_>1 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 4 2 -1.</_><_>2 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 18 12 -1.</_><_>8 0 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 18 13 -1.</_><_>8 0 6 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 21 1 -1.</_><_>9 0 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 15 3 -1.</_><_>2 1 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 19 10 -1.</_><_>2 5 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 0 21 6 -1.</_><_>2 2 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 4 2 -1.</_><_>4 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 8 4 -1.</_><_>2 1 4 2 2.</_><_>6 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 20 9 -1.</_><_>2 4 20 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 1 22 9 -1.</_><_>2 4 22 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 2 -1.</_><_>4 2 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 6 10 -1.</_><_>2 2 3 5 2.</_><_>5 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 10 12 -1.</_><_>2 2 5 6 2.</_><_>7 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 9 2 -1.</_><_>2 3 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 2 20 12 -1.</_><_>2 6 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 3 1 -1.</_><_>3 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 4 5 -1.</_><_>4 3 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 6 6 -1.</_><_>2 3 3 3 2.</_><_>5 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 8 6 -1.</_><_>2 3 4 3 2.</_><_>6 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 14 20 -1.</_><_>9 3 7 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 9 6 -1.</_><_>2 5 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 14 16 -1.</_><_>2 11 14 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 3 21 20 -1.</_><_>2 13 21 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 3 2 -1.</_><_>3 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 5 22 12 -1.</_><_>13 5 11 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 3 10 -1.</_><_>2 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 6 18 4 -1.</_><_>2 6 9 2 2.</_><_>11 8 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 3 1 -1.</_><_>3 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 6 7 -1.</_><_>5 7 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 8 3 -1.</_><_>6 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 7 21 17 -1.</_><_>9 7 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 21 7 -1.</_><_>9 8 7 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 8 22 16 -1.</_><_>2 16 22 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 2 2 -1.</_><_>2 9 1 1 2.</_><_>3 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 9 20 14 -1.</_><_>2 16 20 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 10 15 1 -1.</_><_>7 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 4 4 -1.</_><_>2 11 2 2 2.</_><_>4 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 6 9 -1.</_><_>4 11 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 12 13 -1.</_><_>6 11 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 11 17 12 -1.</_><_>2 17 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 2 2 -1.</_><_>2 12 1 1 2.</_><_>3 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 12 12 -1.</_><_>6 12 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 12 20 12 -1.</_><_>2 18 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 6 1 -1.</_><_>4 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 13 20 10 -1.</_><_>2 18 20 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 14 8 6 -1.</_><_>2 14 4 3 2.</_><_>6 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 15 3 9 -1.</_><_>2 18 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 16 2 2 -1.</_><_>2 16 1 1 2.</_><_>3 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 17 17 6 -1.</_><_>2 19 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 6 2 -1.</_><_>4 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 18 2 6 -1.</_><_>2 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 19 2 2 -1.</_><_>2 19 1 1 2.</_><_>3 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 20 17 3 -1.</_><_>2 21 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 21 20 2 -1.</_><_>2 21 10 1 2.</_><_>12 22 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 6 1 -1.</_><_>4 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 7 2 -1.</_><_>2 23 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 8 2 -1.</_><_>2 23 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>2 22 15 2 -1.</_><_>2 23 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 1 14 -1.</_><_>3 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 6 12 -1.</_><_>3 0 3 6 2.</_><_>6 6 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 6 16 -1.</_><_>3 0 3 8 2.</_><_>6 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 12 13 -1.</_><_>7 0 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 8 15 -1.</_><_>7 0 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 18 11 -1.</_><_>9 0 6 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 14 6 -1.</_><_>3 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 16 2 -1.</_><_>3 1 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 0 19 9 -1.</_><_>3 3 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 6 14 -1.</_><_>3 1 3 7 2.</_><_>6 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 12 23 -1.</_><_>9 1 6 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 1 12 3 -1.</_><_>3 2 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 1 6 -1.</_><_>3 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 6 8 -1.</_><_>3 2 3 4 2.</_><_>6 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 8 6 -1.</_><_>3 2 4 3 2.</_><_>7 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 16 22 -1.</_><_>3 2 8 11 2.</_><_>11 13 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 2 18 22 -1.</_><_>3 13 18 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 6 1 -1.</_><_>5 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 10 10 -1.</_><_>3 3 5 5 2.</_><_>8 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 5 20 -1.</_><_>3 13 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 6 2 -1.</_><_>3 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 15 14 -1.</_><_>3 10 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 3 17 20 -1.</_><_>3 13 17 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 2 18 -1.</_><_>3 10 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 5 6 -1.</_><_>3 6 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 6 2 -1.</_><_>3 5 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 12 8 -1.</_><_>3 4 6 4 2.</_><_>9 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 4 19 14 -1.</_><_>3 11 19 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 5 18 6 -1.</_><_>9 5 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 2 2 -1.</_><_>4 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 10 3 -1.</_><_>8 6 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 16 4 -1.</_><_>3 6 8 2 2.</_><_>11 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 20 18 -1.</_><_>13 6 10 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 6 15 18 -1.</_><_>3 15 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 7 2 2 -1.</_><_>3 7 1 1 2.</_><_>4 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 8 9 11 -1.</_><_>6 8 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 11 4 -1.</_><_>3 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 10 19 9 -1.</_><_>3 13 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 11 21 13 -1.</_><_>10 11 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 9 8 -1.</_><_>6 12 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 12 19 10 -1.</_><_>3 17 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 6 3 -1.</_><_>5 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 13 10 -1.</_><_>3 18 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 13 20 10 -1.</_><_>3 18 20 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 14 12 10 -1.</_><_>3 19 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 2 2 -1.</_><_>3 15 1 1 2.</_><_>4 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 6 5 -1.</_><_>5 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 15 12 3 -1.</_><_>3 16 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 1 3 -1.</_><_>3 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 2 6 -1.</_><_>3 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 18 18 6 -1.</_><_>3 20 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 19 2 4 -1.</_><_>3 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 22 2 2 -1.</_><_>3 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>3 23 4 1 -1.</_><_>5 23 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 4 4 -1.</_><_>4 0 2 2 2.</_><_>6 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 6 2 -1.</_><_>4 0 3 1 2.</_><_>7 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 15 8 -1.</_><_>9 0 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 9 9 -1.</_><_>4 3 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 20 24 -1.</_><_>14 0 10 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 14 2 -1.</_><_>4 1 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 16 6 -1.</_><_>4 2 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 16 6 -1.</_><_>4 3 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 16 15 -1.</_><_>4 5 16 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 0 18 6 -1.</_><_>4 2 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 4 15 -1.</_><_>4 6 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 12 14 -1.</_><_>8 1 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 14 12 -1.</_><_>4 5 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 1 18 18 -1.</_><_>4 10 18 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 2 3 -1.</_><_>4 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 2 16 16 -1.</_><_>4 10 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 1 10 -1.</_><_>4 8 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 2 14 -1.</_><_>4 10 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 15 8 -1.</_><_>4 7 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 3 20 6 -1.</_><_>4 5 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 3 1 -1.</_><_>5 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 8 12 -1.</_><_>4 4 4 6 2.</_><_>8 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 5 6 -1.</_><_>4 6 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 20 8 -1.</_><_>4 4 10 4 2.</_><_>14 8 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 4 17 12 -1.</_><_>4 10 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 6 6 -1.</_><_>4 7 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 5 17 3 -1.</_><_>4 6 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 4 3 -1.</_><_>4 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 16 2 -1.</_><_>4 6 8 1 2.</_><_>12 7 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 6 16 18 -1.</_><_>4 15 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 7 18 8 -1.</_><_>10 7 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 3 4 -1.</_><_>5 8 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 16 4 -1.</_><_>4 8 8 2 2.</_><_>12 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 8 20 12 -1.</_><_>4 12 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 6 10 -1.</_><_>4 9 3 5 2.</_><_>7 14 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 9 20 2 -1.</_><_>14 9 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 6 2 -1.</_><_>6 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 3 4 -1.</_><_>4 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 10 11 3 -1.</_><_>4 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 12 7 4 -1.</_><_>4 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 3 2 -1.</_><_>4 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 13 11 4 -1.</_><_>4 15 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 4 7 -1.</_><_>6 14 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 6 6 -1.</_><_>4 14 3 3 2.</_><_>7 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 14 8 2 -1.</_><_>4 15 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 2 1 -1.</_><_>5 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 6 6 -1.</_><_>7 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 15 14 9 -1.</_><_>4 18 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 3 8 -1.</_><_>5 16 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 6 2 -1.</_><_>4 16 3 1 2.</_><_>7 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 16 12 2 -1.</_><_>4 16 6 1 2.</_><_>10 17 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 6 2 -1.</_><_>6 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 11 6 -1.</_><_>4 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 17 12 3 -1.</_><_>4 18 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 19 2 2 -1.</_><_>4 19 1 1 2.</_><_>5 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 2 2 -1.</_><_>4 20 1 1 2.</_><_>5 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>4 20 15 3 -1.</_><_>4 21 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 6 8 -1.</_><_>8 0 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 8 11 -1.</_><_>9 0 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 1 -1.</_><_>10 0 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 18 12 -1.</_><_>11 0 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 1 -1.</_><_>12 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 12 6 -1.</_><_>5 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 14 15 -1.</_><_>5 5 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 0 15 15 -1.</_><_>5 5 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 3 15 -1.</_><_>5 6 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 12 3 -1.</_><_>9 1 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 18 16 -1.</_><_>5 1 9 8 2.</_><_>14 9 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 1 12 6 -1.</_><_>5 3 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 2 2 -1.</_><_>5 2 1 1 2.</_><_>6 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 13 20 -1.</_><_>5 12 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 14 12 -1.</_><_>5 6 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 2 14 22 -1.</_><_>5 13 14 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 4 13 20 -1.</_><_>5 14 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 1 16 -1.</_><_>5 13 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 5 15 3 -1.</_><_>10 5 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 6 18 3 -1.</_><_>11 6 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 7 16 2 -1.</_><_>5 7 8 1 2.</_><_>13 8 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 7 18 2 -1.</_><_>5 7 9 1 2.</_><_>14 8 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 4 2 -1.</_><_>5 8 2 1 2.</_><_>7 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 2 8 -1.</_><_>5 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 7 6 -1.</_><_>5 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 12 12 -1.</_><_>5 14 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 8 14 12 -1.</_><_>5 14 14 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 1 4 -1.</_><_>5 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 9 3 6 -1.</_><_>5 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 10 1 6 -1.</_><_>5 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 1 12 -1.</_><_>5 17 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 4 6 -1.</_><_>5 11 2 3 2.</_><_>7 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 8 4 -1.</_><_>5 11 4 2 2.</_><_>9 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 11 13 12 -1.</_><_>5 15 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 5 6 -1.</_><_>5 14 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 13 2 -1.</_><_>5 13 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 12 14 3 -1.</_><_>5 13 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 13 4 4 -1.</_><_>5 13 2 2 2.</_><_>7 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 14 9 2 -1.</_><_>5 15 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 6 2 -1.</_><_>7 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 15 12 9 -1.</_><_>5 18 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 12 2 -1.</_><_>5 16 6 1 2.</_><_>11 17 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 16 14 4 -1.</_><_>5 16 7 2 2.</_><_>12 18 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 6 2 -1.</_><_>7 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 2 6 -1.</_><_>5 19 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 17 10 6 -1.</_><_>5 20 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 14 2 -1.</_><_>5 18 7 1 2.</_><_>12 19 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 18 16 6 -1.</_><_>5 20 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 2 2 -1.</_><_>5 19 1 1 2.</_><_>6 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 19 4 4 -1.</_><_>5 21 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 9 1 -1.</_><_>8 20 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 20 12 2 -1.</_><_>5 21 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 1 2 -1.</_><_>5 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>5 22 17 2 -1.</_><_>5 23 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 5 15 -1.</_><_>6 5 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 18 9 -1.</_><_>15 0 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 11 6 -1.</_><_>6 2 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 12 12 -1.</_><_>6 4 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 13 6 -1.</_><_>6 2 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 13 9 -1.</_><_>6 3 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 6 -1.</_><_>6 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 14 12 -1.</_><_>6 4 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 15 2 -1.</_><_>6 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 0 15 4 -1.</_><_>6 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 4 16 -1.</_><_>6 1 2 8 2.</_><_>8 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 8 16 -1.</_><_>10 1 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 8 3 -1.</_><_>6 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 9 9 -1.</_><_>6 4 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 12 16 -1.</_><_>6 9 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 1 16 9 -1.</_><_>6 4 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 2 2 -1.</_><_>6 2 1 1 2.</_><_>7 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 9 5 -1.</_><_>9 2 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 10 20 -1.</_><_>6 12 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 2 12 12 -1.</_><_>6 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 12 6 -1.</_><_>10 4 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 4 11 3 -1.</_><_>6 5 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 2 6 -1.</_><_>6 7 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 3 3 -1.</_><_>6 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 15 2 -1.</_><_>11 5 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 16 14 -1.</_><_>6 5 8 7 2.</_><_>14 12 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 13 16 -1.</_><_>6 13 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 5 14 18 -1.</_><_>6 14 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 3 2 -1.</_><_>7 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 3 3 -1.</_><_>6 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 6 16 2 -1.</_><_>6 6 8 1 2.</_><_>14 7 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 3 6 -1.</_><_>6 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 6 4 -1.</_><_>6 8 3 2 2.</_><_>9 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 8 14 2 -1.</_><_>6 8 7 1 2.</_><_>13 9 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 4 3 -1.</_><_>8 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 6 6 -1.</_><_>6 11 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 9 12 4 -1.</_><_>6 9 6 2 2.</_><_>12 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 2 4 -1.</_><_>7 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 13 10 -1.</_><_>6 15 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 10 16 6 -1.</_><_>6 12 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 11 1 3 -1.</_><_>6 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 3 2 -1.</_><_>6 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 6 4 -1.</_><_>6 12 3 2 2.</_><_>9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 12 12 12 -1.</_><_>6 12 6 6 2.</_><_>12 18 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 6 4 -1.</_><_>6 13 3 2 2.</_><_>9 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 13 8 4 -1.</_><_>6 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 2 2 -1.</_><_>6 14 1 1 2.</_><_>7 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 3 8 -1.</_><_>7 14 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 10 9 -1.</_><_>6 17 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 14 13 4 -1.</_><_>6 16 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 15 12 9 -1.</_><_>6 18 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 6 5 -1.</_><_>8 16 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 16 14 8 -1.</_><_>6 20 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 17 6 2 -1.</_><_>8 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 17 10 6 -1.</_><_>6 20 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 8 6 -1.</_><_>6 20 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 18 13 6 -1.</_><_>6 21 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 20 13 4 -1.</_><_>6 22 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 21 10 3 -1.</_><_>6 22 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 1 2 -1.</_><_>6 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 12 2 -1.</_><_>6 23 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>6 22 17 2 -1.</_><_>6 23 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 12 10 -1.</_><_>7 5 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 12 14 -1.</_><_>7 7 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 0 13 9 -1.</_><_>7 3 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 2 -1.</_><_>7 1 5 1 2.</_><_>12 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 12 5 -1.</_><_>13 1 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 7 9 -1.</_><_>7 4 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 1 10 12 -1.</_><_>7 5 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 2 2 -1.</_><_>7 2 1 1 2.</_><_>8 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 6 1 -1.</_><_>9 2 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 2 3 -1.</_><_>7 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 7 2 -1.</_><_>7 3 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 2 11 14 -1.</_><_>7 9 11 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 12 4 -1.</_><_>11 4 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 4 15 3 -1.</_><_>7 5 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 1 9 -1.</_><_>7 8 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 2 8 -1.</_><_>7 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 8 2 -1.</_><_>7 5 4 1 2.</_><_>11 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 8 4 -1.</_><_>7 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 5 16 3 -1.</_><_>7 6 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 6 8 7 -1.</_><_>11 6 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 7 9 6 -1.</_><_>7 9 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 1 9 -1.</_><_>7 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 8 2 6 -1.</_><_>7 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 1 4 -1.</_><_>7 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 1 9 -1.</_><_>7 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 2 4 -1.</_><_>7 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 3 6 -1.</_><_>7 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 6 6 -1.</_><_>7 9 3 3 2.</_><_>10 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 4 6 -1.</_><_>7 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 11 4 -1.</_><_>7 11 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 9 12 6 -1.</_><_>7 11 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 2 2 -1.</_><_>7 10 1 1 2.</_><_>8 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 4 6 -1.</_><_>7 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 6 6 -1.</_><_>7 12 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 8 2 -1.</_><_>7 11 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 8 6 -1.</_><_>7 12 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 10 16 6 -1.</_><_>7 10 8 3 2.</_><_>15 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 2 2 -1.</_><_>7 11 1 1 2.</_><_>8 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 2 4 -1.</_><_>7 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 6 4 -1.</_><_>7 11 3 2 2.</_><_>10 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 6 3 -1.</_><_>10 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 11 10 4 -1.</_><_>7 11 5 2 2.</_><_>12 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 10 4 -1.</_><_>7 12 5 2 2.</_><_>12 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 12 12 6 -1.</_><_>7 12 6 3 2.</_><_>13 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 13 15 8 -1.</_><_>12 13 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 14 5 2 -1.</_><_>7 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 15 5 -1.</_><_>12 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 9 3 -1.</_><_>7 16 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 15 10 9 -1.</_><_>7 18 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 17 10 6 -1.</_><_>7 19 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 18 11 6 -1.</_><_>7 20 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 19 10 4 -1.</_><_>7 21 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 3 1 -1.</_><_>8 21 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 10 2 -1.</_><_>7 21 5 1 2.</_><_>12 22 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 21 15 3 -1.</_><_>7 22 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>7 22 7 2 -1.</_><_>7 23 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 6 4 -1.</_><_>8 0 3 2 2.</_><_>11 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 5 -1.</_><_>11 0 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 8 9 -1.</_><_>8 3 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 6 -1.</_><_>8 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 9 9 -1.</_><_>8 3 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 10 9 -1.</_><_>8 3 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 10 22 -1.</_><_>8 11 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 11 6 -1.</_><_>8 2 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 0 14 21 -1.</_><_>8 7 14 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 6 4 -1.</_><_>11 1 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 12 7 -1.</_><_>12 1 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 15 15 -1.</_><_>13 1 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 8 12 -1.</_><_>8 5 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 1 9 9 -1.</_><_>8 4 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 8 2 -1.</_><_>8 2 4 1 2.</_><_>12 3 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 2 6 9 -1.</_><_>8 5 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 3 4 -1.</_><_>9 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 12 21 -1.</_><_>14 3 6 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 3 14 17 -1.</_><_>15 3 7 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 1 4 -1.</_><_>8 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 4 17 -1.</_><_>10 5 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 5 7 18 -1.</_><_>8 14 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 2 6 -1.</_><_>8 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 4 8 -1.</_><_>8 6 2 4 2.</_><_>10 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 12 18 -1.</_><_>14 6 6 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 6 16 15 -1.</_><_>8 11 16 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 1 6 -1.</_><_>8 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 6 2 -1.</_><_>8 7 3 1 2.</_><_>11 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 7 4 2 -1.</_><_>8 8 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 1 4 -1.</_><_>8 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 2 4 -1.</_><_>8 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 2 6 -1.</_><_>8 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 6 6 -1.</_><_>8 8 3 3 2.</_><_>11 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 4 6 -1.</_><_>8 10 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 8 10 6 -1.</_><_>8 10 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 2 6 -1.</_><_>8 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 3 6 -1.</_><_>8 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 16 10 -1.</_><_>8 9 8 5 2.</_><_>16 14 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 10 3 -1.</_><_>8 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 9 10 6 -1.</_><_>8 11 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 2 4 -1.</_><_>8 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 4 4 -1.</_><_>8 10 2 2 2.</_><_>10 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 3 4 -1.</_><_>8 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 6 4 -1.</_><_>8 10 3 2 2.</_><_>11 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 6 6 -1.</_><_>8 10 3 3 2.</_><_>11 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 8 6 -1.</_><_>8 10 4 3 2.</_><_>12 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 16 6 -1.</_><_>8 10 8 3 2.</_><_>16 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 10 9 12 -1.</_><_>8 14 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 4 -1.</_><_>8 11 2 2 2.</_><_>10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 4 6 -1.</_><_>8 11 2 3 2.</_><_>10 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 3 6 -1.</_><_>8 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 11 8 12 -1.</_><_>8 15 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 2 2 -1.</_><_>8 12 1 1 2.</_><_>9 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 2 4 -1.</_><_>8 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 4 4 -1.</_><_>8 12 2 2 2.</_><_>10 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 3 4 -1.</_><_>8 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 6 10 -1.</_><_>8 12 3 5 2.</_><_>11 17 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 8 4 -1.</_><_>8 12 4 2 2.</_><_>12 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 10 4 -1.</_><_>8 12 5 2 2.</_><_>13 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 12 6 12 -1.</_><_>8 16 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 3 6 -1.</_><_>9 13 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 2 6 -1.</_><_>8 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 4 6 -1.</_><_>8 13 2 3 2.</_><_>10 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 13 5 3 -1.</_><_>8 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 1 6 -1.</_><_>8 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 4 4 -1.</_><_>8 14 2 2 2.</_><_>10 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 4 3 -1.</_><_>10 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 3 6 -1.</_><_>8 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 14 9 3 -1.</_><_>8 15 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 15 12 3 -1.</_><_>8 16 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 2 2 -1.</_><_>8 16 1 1 2.</_><_>9 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 16 4 4 -1.</_><_>8 16 2 2 2.</_><_>10 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 17 2 2 -1.</_><_>8 17 1 1 2.</_><_>9 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 17 9 6 -1.</_><_>8 19 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 5 6 -1.</_><_>8 20 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 6 6 -1.</_><_>8 20 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 7 4 -1.</_><_>8 20 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 9 6 -1.</_><_>8 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 18 13 6 -1.</_><_>8 20 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 2 2 -1.</_><_>8 20 1 1 2.</_><_>9 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 20 8 4 -1.</_><_>8 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 1 2 -1.</_><_>8 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>8 22 9 2 -1.</_><_>11 22 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 2 -1.</_><_>11 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 4 4 -1.</_><_>11 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 6 18 -1.</_><_>11 0 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 10 4 -1.</_><_>14 0 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 10 16 -1.</_><_>9 0 5 8 2.</_><_>14 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 10 6 -1.</_><_>9 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 11 6 -1.</_><_>9 2 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 0 15 22 -1.</_><_>9 11 15 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 4 6 -1.</_><_>9 1 2 3 2.</_><_>11 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 12 12 -1.</_><_>13 1 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 1 5 20 -1.</_><_>9 11 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 2 6 -1.</_><_>9 2 1 3 2.</_><_>10 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 6 6 -1.</_><_>9 4 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 12 6 -1.</_><_>9 2 6 3 2.</_><_>15 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 2 9 12 -1.</_><_>9 8 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 3 5 9 -1.</_><_>9 6 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 6 2 -1.</_><_>9 4 3 1 2.</_><_>12 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 4 14 8 -1.</_><_>9 4 7 4 2.</_><_>16 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 3 1 -1.</_><_>10 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 3 6 -1.</_><_>10 5 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 14 8 -1.</_><_>9 5 7 4 2.</_><_>16 9 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 5 10 18 -1.</_><_>9 14 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 4 8 -1.</_><_>9 6 2 4 2.</_><_>11 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 3 2 -1.</_><_>9 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 3 4 -1.</_><_>9 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 14 6 -1.</_><_>9 6 7 3 2.</_><_>16 9 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 7 18 -1.</_><_>9 12 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 6 8 18 -1.</_><_>9 12 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 1 2 -1.</_><_>9 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 2 -1.</_><_>9 7 1 1 2.</_><_>10 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 1 4 -1.</_><_>9 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 1 9 -1.</_><_>9 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 6 -1.</_><_>9 9 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 4 4 -1.</_><_>9 7 2 2 2.</_><_>11 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 2 9 -1.</_><_>9 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 5 6 -1.</_><_>9 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 15 7 -1.</_><_>14 7 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 7 6 6 -1.</_><_>9 10 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 1 2 -1.</_><_>9 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 2 2 -1.</_><_>9 8 1 1 2.</_><_>10 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 1 4 -1.</_><_>9 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 4 4 -1.</_><_>9 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 8 8 -1.</_><_>9 8 4 4 2.</_><_>13 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 6 14 -1.</_><_>9 15 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 8 12 3 -1.</_><_>9 9 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 2 6 -1.</_><_>9 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 3 2 -1.</_><_>9 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 8 -1.</_><_>9 9 3 4 2.</_><_>12 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 5 2 -1.</_><_>9 10 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 6 6 -1.</_><_>9 11 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 9 8 2 -1.</_><_>9 10 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 2 2 -1.</_><_>9 10 1 1 2.</_><_>10 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 1 4 -1.</_><_>9 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 3 4 -1.</_><_>9 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 3 6 -1.</_><_>9 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 10 15 4 -1.</_><_>14 10 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 2 2 -1.</_><_>9 11 1 1 2.</_><_>10 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 8 8 -1.</_><_>9 11 4 4 2.</_><_>13 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 6 6 -1.</_><_>9 13 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 11 14 10 -1.</_><_>9 11 7 5 2.</_><_>16 16 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 2 2 -1.</_><_>9 12 1 1 2.</_><_>10 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 4 4 -1.</_><_>9 12 2 2 2.</_><_>11 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 4 10 -1.</_><_>9 12 2 5 2.</_><_>11 17 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 3 12 -1.</_><_>9 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 4 6 -1.</_><_>9 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 12 11 -1.</_><_>13 12 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 15 4 -1.</_><_>14 12 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 5 12 -1.</_><_>9 16 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 12 15 6 -1.</_><_>14 12 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 2 2 -1.</_><_>9 13 1 1 2.</_><_>10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 6 4 -1.</_><_>9 13 3 2 2.</_><_>12 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 4 6 -1.</_><_>9 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 15 11 -1.</_><_>14 13 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 13 6 4 -1.</_><_>9 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 2 8 -1.</_><_>9 18 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 5 6 -1.</_><_>9 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 15 6 -1.</_><_>14 14 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 14 7 9 -1.</_><_>9 17 7 3 3.</_></rects>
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
      <rects><_>9 16 6 2 -1.</_><_>9 16 3 1 2.</_><_>12 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 3 6 -1.</_><_>9 19 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 16 5 2 -1.</_><_>9 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 3 1 -1.</_><_>10 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 17 14 2 -1.</_><_>16 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 18 9 6 -1.</_><_>9 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 19 2 2 -1.</_><_>9 19 1 1 2.</_><_>10 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 3 1 -1.</_><_>10 20 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 20 4 4 -1.</_><_>9 20 2 2 2.</_><_>11 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>9 21 2 2 -1.</_><_>9 21 1 1 2.</_><_>10 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 2 2 -1.</_><_>10 0 1 1 2.</_><_>11 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 2 -1.</_><_>10 0 2 1 2.</_><_>12 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 4 -1.</_><_>10 0 2 2 2.</_><_>12 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 4 3 -1.</_><_>12 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 9 1 -1.</_><_>13 0 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 10 5 -1.</_><_>15 0 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 12 11 -1.</_><_>16 0 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 0 9 20 -1.</_><_>10 10 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 4 4 -1.</_><_>10 1 2 2 2.</_><_>12 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 12 4 -1.</_><_>10 1 6 2 2.</_><_>16 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 1 8 6 -1.</_><_>10 3 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 3 11 -1.</_><_>11 2 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 6 3 -1.</_><_>13 2 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 2 12 2 -1.</_><_>10 2 6 1 2.</_><_>16 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 4 2 -1.</_><_>10 4 2 1 2.</_><_>12 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 4 4 4 -1.</_><_>10 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 5 4 4 -1.</_><_>10 5 2 2 2.</_><_>12 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 1 4 -1.</_><_>10 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 4 4 -1.</_><_>10 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 6 6 18 -1.</_><_>10 15 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 1 4 -1.</_><_>10 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 5 9 -1.</_><_>10 10 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 7 9 -1.</_><_>10 10 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 7 14 16 -1.</_><_>10 7 7 8 2.</_><_>17 15 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 3 1 -1.</_><_>11 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 6 2 -1.</_><_>10 8 3 1 2.</_><_>13 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 8 10 10 -1.</_><_>10 13 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 1 2 -1.</_><_>10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 1 4 -1.</_><_>10 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 2 6 -1.</_><_>10 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 5 3 -1.</_><_>10 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 10 15 -1.</_><_>15 9 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 9 9 12 -1.</_><_>10 13 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 6 -1.</_><_>10 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 9 -1.</_><_>10 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 6 -1.</_><_>10 10 2 3 2.</_><_>12 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 2 12 -1.</_><_>10 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 6 4 -1.</_><_>10 10 3 2 2.</_><_>13 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 3 9 -1.</_><_>10 13 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 4 6 -1.</_><_>10 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 8 6 -1.</_><_>10 10 4 3 2.</_><_>14 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 5 6 -1.</_><_>10 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 10 5 9 -1.</_><_>10 13 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 2 6 -1.</_><_>10 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 3 9 -1.</_><_>10 14 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 5 4 -1.</_><_>10 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 5 6 -1.</_><_>10 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 6 3 -1.</_><_>10 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 11 7 3 -1.</_><_>10 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 2 6 -1.</_><_>10 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 3 4 -1.</_><_>10 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 4 6 -1.</_><_>10 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 12 8 -1.</_><_>14 12 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 12 6 6 -1.</_><_>10 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 2 6 -1.</_><_>10 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 13 12 9 -1.</_><_>14 13 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 2 2 -1.</_><_>10 14 1 1 2.</_><_>11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 4 -1.</_><_>10 14 2 2 2.</_><_>12 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 4 6 -1.</_><_>10 14 2 3 2.</_><_>12 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 5 9 -1.</_><_>10 17 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 5 8 -1.</_><_>10 18 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 14 14 4 -1.</_><_>17 14 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 2 2 -1.</_><_>10 15 1 1 2.</_><_>11 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 15 4 4 -1.</_><_>10 15 2 2 2.</_><_>12 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 3 1 -1.</_><_>11 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 2 2 -1.</_><_>10 16 1 1 2.</_><_>11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 16 8 2 -1.</_><_>10 16 4 1 2.</_><_>14 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 4 -1.</_><_>10 18 2 2 2.</_><_>12 20 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 6 -1.</_><_>10 18 2 3 2.</_><_>12 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 4 -1.</_><_>10 20 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 18 4 6 -1.</_><_>10 20 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 20 3 4 -1.</_><_>10 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 21 6 1 -1.</_><_>12 21 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>10 22 5 2 -1.</_><_>10 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 1 3 -1.</_><_>11 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 1 20 -1.</_><_>11 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 12 4 -1.</_><_>11 0 6 2 2.</_><_>17 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 0 12 11 -1.</_><_>17 0 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 2 2 -1.</_><_>11 1 1 1 2.</_><_>12 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 3 10 -1.</_><_>12 1 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 1 4 2 -1.</_><_>13 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 10 8 -1.</_><_>11 2 5 4 2.</_><_>16 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 2 10 9 -1.</_><_>11 5 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 6 17 -1.</_><_>14 3 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 8 4 -1.</_><_>11 3 4 2 2.</_><_>15 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 10 6 -1.</_><_>11 3 5 3 2.</_><_>16 6 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 12 4 -1.</_><_>11 3 6 2 2.</_><_>17 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 3 10 9 -1.</_><_>11 6 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 4 12 11 -1.</_><_>15 4 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 2 2 -1.</_><_>11 5 1 1 2.</_><_>12 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 5 2 4 -1.</_><_>11 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 3 -1.</_><_>12 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 2 3 -1.</_><_>11 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 4 4 -1.</_><_>11 6 2 2 2.</_><_>13 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 4 18 -1.</_><_>13 6 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 3 4 -1.</_><_>11 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 6 5 2 -1.</_><_>11 7 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 4 -1.</_><_>11 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 6 -1.</_><_>11 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 1 6 -1.</_><_>11 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 3 4 -1.</_><_>11 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 7 8 8 -1.</_><_>11 11 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 3 1 -1.</_><_>12 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 1 4 -1.</_><_>11 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 2 -1.</_><_>11 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 4 -1.</_><_>11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 2 9 -1.</_><_>11 11 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 12 5 -1.</_><_>15 8 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 8 12 12 -1.</_><_>11 8 6 6 2.</_><_>17 14 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 1 -1.</_><_>12 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 2 -1.</_><_>11 9 1 1 2.</_><_>12 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 1 4 -1.</_><_>11 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 3 2 -1.</_><_>12 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 6 -1.</_><_>11 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 9 -1.</_><_>11 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 2 10 -1.</_><_>11 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 9 4 6 -1.</_><_>11 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 2 -1.</_><_>11 10 1 1 2.</_><_>12 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 4 -1.</_><_>11 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 2 6 -1.</_><_>11 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 4 8 -1.</_><_>11 10 2 4 2.</_><_>13 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 3 3 -1.</_><_>11 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 10 6 4 -1.</_><_>11 12 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 2 -1.</_><_>11 11 1 1 2.</_><_>12 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 2 4 -1.</_><_>11 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 3 6 -1.</_><_>11 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 4 4 -1.</_><_>11 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 11 8 6 -1.</_><_>15 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 2 2 -1.</_><_>11 12 1 1 2.</_><_>12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 6 1 -1.</_><_>14 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 5 6 -1.</_><_>11 14 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 5 9 -1.</_><_>11 15 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 12 12 8 -1.</_><_>11 12 6 4 2.</_><_>17 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 1 4 -1.</_><_>11 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 3 4 -1.</_><_>12 13 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 6 10 -1.</_><_>11 13 3 5 2.</_><_>14 18 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 13 5 8 -1.</_><_>11 17 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 2 2 -1.</_><_>11 14 1 1 2.</_><_>12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 2 4 -1.</_><_>11 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 6 4 -1.</_><_>11 14 3 2 2.</_><_>14 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 14 6 4 -1.</_><_>11 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 3 1 -1.</_><_>12 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 15 2 2 -1.</_><_>11 15 1 1 2.</_><_>12 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 1 2 -1.</_><_>11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 2 2 -1.</_><_>11 16 1 1 2.</_><_>12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 2 4 -1.</_><_>11 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 16 12 6 -1.</_><_>11 16 6 3 2.</_><_>17 19 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 17 6 1 -1.</_><_>13 17 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 3 1 -1.</_><_>12 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 18 4 4 -1.</_><_>11 20 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 19 6 4 -1.</_><_>11 21 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>11 23 9 1 -1.</_><_>14 23 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 1 2 -1.</_><_>12 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 6 18 -1.</_><_>12 0 3 9 2.</_><_>15 9 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 12 1 -1.</_><_>18 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 4 -1.</_><_>12 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 0 8 8 -1.</_><_>12 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 3 22 -1.</_><_>12 12 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 17 -1.</_><_>16 1 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 21 -1.</_><_>16 1 4 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 1 12 23 -1.</_><_>16 1 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 4 2 -1.</_><_>12 2 2 1 2.</_><_>14 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 9 14 -1.</_><_>15 2 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 8 10 -1.</_><_>12 2 4 5 2.</_><_>16 7 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 10 4 -1.</_><_>12 2 5 2 2.</_><_>17 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 10 8 -1.</_><_>12 2 5 4 2.</_><_>17 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 2 12 8 -1.</_><_>18 2 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 3 3 -1.</_><_>12 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 4 6 18 -1.</_><_>12 13 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 3 6 -1.</_><_>12 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 5 12 18 -1.</_><_>16 5 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 1 2 -1.</_><_>12 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 4 15 -1.</_><_>14 6 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 7 -1.</_><_>16 6 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 9 -1.</_><_>16 6 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 6 12 14 -1.</_><_>12 6 6 7 2.</_><_>18 13 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 4 2 -1.</_><_>12 7 2 1 2.</_><_>14 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 2 4 -1.</_><_>12 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 3 6 -1.</_><_>12 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 4 4 -1.</_><_>12 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 12 17 -1.</_><_>16 7 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 7 8 6 -1.</_><_>12 9 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 2 -1.</_><_>12 8 1 1 2.</_><_>13 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 2 6 -1.</_><_>12 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 3 4 -1.</_><_>12 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 3 6 -1.</_><_>12 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 8 8 2 -1.</_><_>12 8 4 1 2.</_><_>16 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 2 -1.</_><_>12 9 1 1 2.</_><_>13 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 1 8 -1.</_><_>12 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 2 6 -1.</_><_>12 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 9 3 6 -1.</_><_>12 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 2 -1.</_><_>12 10 1 1 2.</_><_>13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 1 4 -1.</_><_>12 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 2 -1.</_><_>12 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 2 12 -1.</_><_>12 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 2 -1.</_><_>12 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 4 4 -1.</_><_>12 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 12 10 -1.</_><_>16 10 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 10 12 6 -1.</_><_>12 10 6 3 2.</_><_>18 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 11 8 4 -1.</_><_>12 13 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 8 10 -1.</_><_>12 12 4 5 2.</_><_>16 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 12 8 2 -1.</_><_>12 13 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 2 6 -1.</_><_>12 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 6 3 -1.</_><_>14 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 2 9 -1.</_><_>12 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 13 5 4 -1.</_><_>12 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 2 3 -1.</_><_>12 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 15 4 3 -1.</_><_>12 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 3 3 -1.</_><_>13 16 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 10 8 -1.</_><_>12 16 5 4 2.</_><_>17 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 16 12 4 -1.</_><_>18 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 2 4 -1.</_><_>12 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 17 5 3 -1.</_><_>12 18 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 3 1 -1.</_><_>13 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 18 3 3 -1.</_><_>12 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 19 2 2 -1.</_><_>12 19 1 1 2.</_><_>13 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 20 6 1 -1.</_><_>14 20 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 21 9 3 -1.</_><_>15 21 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 1 2 -1.</_><_>12 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>12 22 4 1 -1.</_><_>14 22 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 7 -1.</_><_>15 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 4 19 -1.</_><_>15 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 8 4 -1.</_><_>13 0 4 2 2.</_><_>17 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 0 8 18 -1.</_><_>13 6 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 8 8 -1.</_><_>13 1 4 4 2.</_><_>17 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 1 10 1 -1.</_><_>18 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 2 14 -1.</_><_>13 2 1 7 2.</_><_>14 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 6 6 -1.</_><_>13 2 3 3 2.</_><_>16 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 8 4 -1.</_><_>13 2 4 2 2.</_><_>17 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 2 10 12 -1.</_><_>13 6 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 4 10 5 -1.</_><_>18 4 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 2 4 -1.</_><_>13 5 1 2 2.</_><_>14 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 2 4 -1.</_><_>13 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 3 4 -1.</_><_>13 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 5 9 6 -1.</_><_>13 7 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 4 2 -1.</_><_>13 6 2 1 2.</_><_>15 7 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 2 6 -1.</_><_>13 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 6 9 9 -1.</_><_>13 9 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 2 2 -1.</_><_>13 7 1 1 2.</_><_>14 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 1 4 -1.</_><_>13 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 2 9 -1.</_><_>13 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 3 2 -1.</_><_>13 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 3 9 -1.</_><_>13 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 7 11 12 -1.</_><_>13 11 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 1 2 -1.</_><_>13 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 1 9 -1.</_><_>13 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 3 4 -1.</_><_>13 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 8 3 6 -1.</_><_>13 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 2 2 -1.</_><_>13 9 1 1 2.</_><_>14 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 1 4 -1.</_><_>13 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 9 3 2 -1.</_><_>13 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 2 -1.</_><_>13 10 1 1 2.</_><_>14 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 1 4 -1.</_><_>13 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 2 6 -1.</_><_>13 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 4 4 -1.</_><_>13 10 2 2 2.</_><_>15 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 10 3 6 -1.</_><_>13 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 2 4 -1.</_><_>13 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 3 6 -1.</_><_>13 13 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 11 5 6 -1.</_><_>13 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 12 2 4 -1.</_><_>13 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 4 6 -1.</_><_>13 13 2 3 2.</_><_>15 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 6 4 -1.</_><_>15 13 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 3 4 -1.</_><_>13 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 13 8 8 -1.</_><_>13 13 4 4 2.</_><_>17 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 14 8 8 -1.</_><_>13 14 4 4 2.</_><_>17 18 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 15 2 2 -1.</_><_>13 15 1 1 2.</_><_>14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 16 10 1 -1.</_><_>18 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 4 4 -1.</_><_>13 17 2 2 2.</_><_>15 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 17 6 3 -1.</_><_>15 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 18 1 6 -1.</_><_>13 20 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 22 2 2 -1.</_><_>13 22 1 1 2.</_><_>14 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 23 9 1 -1.</_><_>16 23 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>13 23 10 1 -1.</_><_>18 23 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 4 -1.</_><_>14 0 2 2 2.</_><_>16 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 4 6 -1.</_><_>14 2 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 8 11 -1.</_><_>18 0 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 14 -1.</_><_>14 0 5 7 2.</_><_>19 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 0 10 9 -1.</_><_>14 3 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 2 2 -1.</_><_>14 1 1 1 2.</_><_>15 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 8 8 -1.</_><_>14 1 4 4 2.</_><_>18 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 1 8 14 -1.</_><_>14 1 4 7 2.</_><_>18 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 2 3 -1.</_><_>14 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 8 8 -1.</_><_>14 2 4 4 2.</_><_>18 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 8 12 -1.</_><_>14 2 4 6 2.</_><_>18 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 10 8 -1.</_><_>14 2 5 4 2.</_><_>19 6 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 10 12 -1.</_><_>14 2 5 6 2.</_><_>19 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 2 10 8 -1.</_><_>19 2 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 3 5 3 -1.</_><_>14 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 2 3 -1.</_><_>14 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 5 8 17 -1.</_><_>18 5 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 2 2 -1.</_><_>14 7 1 1 2.</_><_>15 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 2 4 -1.</_><_>14 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 7 4 6 -1.</_><_>14 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 8 7 3 -1.</_><_>14 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 1 6 -1.</_><_>14 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 6 -1.</_><_>14 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 2 6 -1.</_><_>14 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 9 9 2 -1.</_><_>17 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 2 6 -1.</_><_>14 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 8 13 -1.</_><_>18 10 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 10 10 10 -1.</_><_>19 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 2 6 -1.</_><_>14 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 11 4 6 -1.</_><_>14 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 1 4 -1.</_><_>14 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 12 9 4 -1.</_><_>17 12 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 2 6 -1.</_><_>14 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 6 4 -1.</_><_>16 13 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 9 7 -1.</_><_>17 13 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 13 8 8 -1.</_><_>14 13 4 4 2.</_><_>18 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 8 5 -1.</_><_>18 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 10 1 -1.</_><_>19 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 14 10 10 -1.</_><_>14 14 5 5 2.</_><_>19 19 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 6 1 -1.</_><_>16 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 15 3 2 -1.</_><_>14 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 2 2 -1.</_><_>14 16 1 1 2.</_><_>15 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 6 2 -1.</_><_>16 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 16 9 6 -1.</_><_>17 16 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 20 8 4 -1.</_><_>14 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 21 2 3 -1.</_><_>14 22 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 21 10 3 -1.</_><_>19 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 9 2 -1.</_><_>17 22 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>14 22 7 2 -1.</_><_>14 23 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 1 12 -1.</_><_>15 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 3 11 -1.</_><_>16 0 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 0 2 12 -1.</_><_>15 4 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 2 2 -1.</_><_>15 1 1 1 2.</_><_>16 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 6 12 -1.</_><_>18 1 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 9 12 -1.</_><_>18 1 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 9 18 -1.</_><_>18 1 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 8 18 -1.</_><_>19 1 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 1 6 18 -1.</_><_>15 7 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 8 12 -1.</_><_>15 2 4 6 2.</_><_>19 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 2 9 2 -1.</_><_>15 3 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 3 4 6 -1.</_><_>15 3 2 3 2.</_><_>17 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 11 -1.</_><_>18 4 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 4 9 15 -1.</_><_>18 4 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 5 3 6 -1.</_><_>15 7 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 2 2 -1.</_><_>15 6 1 1 2.</_><_>16 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 6 2 4 -1.</_><_>15 6 1 2 2.</_><_>16 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 4 4 -1.</_><_>15 7 2 2 2.</_><_>17 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 7 9 11 -1.</_><_>18 7 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 8 9 12 -1.</_><_>18 8 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 2 2 -1.</_><_>15 9 1 1 2.</_><_>16 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 3 6 -1.</_><_>15 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 9 8 4 -1.</_><_>15 9 4 2 2.</_><_>19 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 2 2 -1.</_><_>15 10 1 1 2.</_><_>16 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 1 8 -1.</_><_>15 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 3 13 -1.</_><_>16 10 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 2 6 -1.</_><_>15 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 9 5 -1.</_><_>18 10 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 10 8 6 -1.</_><_>15 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 2 6 -1.</_><_>15 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 12 2 6 -1.</_><_>15 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 6 7 -1.</_><_>17 13 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 9 8 -1.</_><_>18 13 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 8 6 -1.</_><_>15 13 4 3 2.</_><_>19 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 13 6 4 -1.</_><_>15 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 6 2 -1.</_><_>17 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 6 4 -1.</_><_>17 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 9 4 -1.</_><_>18 14 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 14 9 6 -1.</_><_>18 14 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 15 9 4 -1.</_><_>18 15 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 16 8 8 -1.</_><_>15 16 4 4 2.</_><_>19 20 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 17 2 2 -1.</_><_>15 17 1 1 2.</_><_>16 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 19 2 2 -1.</_><_>15 19 1 1 2.</_><_>16 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 20 5 3 -1.</_><_>15 21 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 1 2 -1.</_><_>15 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>15 21 5 3 -1.</_><_>15 22 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 4 10 -1.</_><_>18 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 8 14 -1.</_><_>16 0 4 7 2.</_><_>20 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 0 5 18 -1.</_><_>16 6 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 6 14 -1.</_><_>16 1 3 7 2.</_><_>19 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 8 8 -1.</_><_>16 1 4 4 2.</_><_>20 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 1 7 3 -1.</_><_>16 2 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 4 20 -1.</_><_>16 2 2 10 2.</_><_>18 12 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 2 8 6 -1.</_><_>16 2 4 3 2.</_><_>20 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 3 3 12 -1.</_><_>16 9 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 4 4 8 -1.</_><_>16 4 2 4 2.</_><_>18 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 2 3 -1.</_><_>16 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 6 4 3 -1.</_><_>16 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 7 3 6 -1.</_><_>16 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 7 6 3 -1.</_><_>16 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 8 1 6 -1.</_><_>16 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 2 2 -1.</_><_>16 9 1 1 2.</_><_>17 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 9 3 15 -1.</_><_>17 9 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 10 2 7 -1.</_><_>17 10 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 2 2 -1.</_><_>16 11 1 1 2.</_><_>17 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 11 8 6 -1.</_><_>20 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 12 6 1 -1.</_><_>18 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 16 8 1 -1.</_><_>20 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 18 5 6 -1.</_><_>16 20 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 19 6 4 -1.</_><_>18 19 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 19 4 3 -1.</_><_>16 20 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 20 2 2 -1.</_><_>16 20 1 1 2.</_><_>17 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 2 2 -1.</_><_>16 21 1 1 2.</_><_>17 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 21 4 3 -1.</_><_>16 22 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 1 2 -1.</_><_>16 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>16 22 2 2 -1.</_><_>16 22 1 1 2.</_><_>17 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 2 2 -1.</_><_>17 0 1 1 2.</_><_>18 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 2 4 -1.</_><_>17 0 1 2 2.</_><_>18 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 3 3 -1.</_><_>18 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 3 6 -1.</_><_>18 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 4 6 -1.</_><_>19 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 3 18 -1.</_><_>17 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 0 7 8 -1.</_><_>17 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 2 12 -1.</_><_>17 1 1 6 2.</_><_>18 7 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 4 14 -1.</_><_>17 1 2 7 2.</_><_>19 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 1 6 2 -1.</_><_>20 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 1 12 -1.</_><_>17 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 3 3 -1.</_><_>17 3 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 2 5 15 -1.</_><_>17 7 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 3 7 -1.</_><_>18 3 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 3 3 -1.</_><_>17 4 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 6 6 -1.</_><_>17 3 3 3 2.</_><_>20 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 3 7 6 -1.</_><_>17 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 4 2 2 -1.</_><_>17 4 1 1 2.</_><_>18 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 2 8 -1.</_><_>17 6 1 4 2.</_><_>18 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 6 3 3 -1.</_><_>17 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 7 1 12 -1.</_><_>17 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 8 6 8 -1.</_><_>19 8 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 9 2 2 -1.</_><_>17 9 1 1 2.</_><_>18 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 11 6 7 -1.</_><_>19 11 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 12 3 12 -1.</_><_>18 12 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 18 6 6 -1.</_><_>17 21 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 20 2 2 -1.</_><_>17 20 1 1 2.</_><_>18 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>17 23 6 1 -1.</_><_>19 23 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 2 -1.</_><_>21 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 0 6 4 -1.</_><_>21 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 6 15 -1.</_><_>20 1 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 6 12 -1.</_><_>18 1 3 6 2.</_><_>21 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 1 4 3 -1.</_><_>18 2 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 3 2 1 -1.</_><_>19 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 6 4 -1.</_><_>20 4 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 4 3 2 -1.</_><_>18 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 3 2 -1.</_><_>19 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 1 16 -1.</_><_>18 13 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 5 6 13 -1.</_><_>20 5 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 1 6 -1.</_><_>18 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 6 6 12 -1.</_><_>21 6 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 8 1 16 -1.</_><_>18 16 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 2 4 -1.</_><_>18 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 9 6 8 -1.</_><_>21 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 2 4 -1.</_><_>18 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 12 6 5 -1.</_><_>20 12 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 14 6 2 -1.</_><_>18 14 3 1 2.</_><_>21 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 16 2 2 -1.</_><_>18 16 1 1 2.</_><_>19 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 17 2 2 -1.</_><_>18 17 1 1 2.</_><_>19 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 19 2 2 -1.</_><_>18 19 1 1 2.</_><_>19 20 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 19 6 2 -1.</_><_>20 19 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 1 2 -1.</_><_>18 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 21 6 3 -1.</_><_>21 21 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 22 6 2 -1.</_><_>21 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>18 23 6 1 -1.</_><_>21 23 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 2 2 -1.</_><_>19 0 1 1 2.</_><_>20 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 2 -1.</_><_>21 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 0 4 12 -1.</_><_>19 0 2 6 2.</_><_>21 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 3 1 -1.</_><_>20 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 1 2 5 -1.</_><_>20 1 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 2 2 -1.</_><_>19 5 1 1 2.</_><_>20 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 5 4 15 -1.</_><_>19 10 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 8 2 2 -1.</_><_>19 8 1 1 2.</_><_>20 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 11 2 4 -1.</_><_>19 11 1 2 2.</_><_>20 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 14 2 2 -1.</_><_>19 14 1 1 2.</_><_>20 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>19 21 4 3 -1.</_><_>21 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 3 21 -1.</_><_>21 0 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 2 6 -1.</_><_>20 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>22 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 0 4 4 -1.</_><_>20 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 3 8 -1.</_><_>21 2 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 2 4 5 -1.</_><_>22 2 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 3 18 -1.</_><_>21 3 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 3 4 6 -1.</_><_>20 6 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 2 2 -1.</_><_>20 4 1 1 2.</_><_>21 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 2 -1.</_><_>22 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 6 -1.</_><_>22 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 4 4 6 -1.</_><_>20 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 5 3 10 -1.</_><_>21 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 5 4 1 -1.</_><_>22 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 6 4 4 -1.</_><_>22 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 9 4 6 -1.</_><_>22 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 13 2 1 -1.</_><_>21 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 4 2 -1.</_><_>22 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 19 4 3 -1.</_><_>22 19 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 21 4 1 -1.</_><_>22 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 2 2 -1.</_><_>20 22 1 1 2.</_><_>21 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>20 22 4 2 -1.</_><_>22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 3 4 -1.</_><_>21 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 0 3 6 -1.</_><_>21 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 2 3 16 -1.</_><_>21 10 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 3 2 3 -1.</_><_>21 4 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 3 3 10 -1.</_><_>21 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 4 2 2 -1.</_><_>21 4 1 1 2.</_><_>22 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 4 3 4 -1.</_><_>22 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 3 1 -1.</_><_>22 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 5 3 3 -1.</_><_>22 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 7 3 1 -1.</_><_>22 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 9 2 6 -1.</_><_>21 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 3 1 -1.</_><_>22 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 2 2 -1.</_><_>21 14 1 1 2.</_><_>22 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 14 3 4 -1.</_><_>22 14 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 15 2 2 -1.</_><_>21 15 1 1 2.</_><_>22 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 17 3 1 -1.</_><_>22 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 21 2 2 -1.</_><_>21 21 1 1 2.</_><_>22 22 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>21 22 2 2 -1.</_><_>21 22 1 1 2.</_><_>22 23 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 4 -1.</_><_>22 0 1 2 2.</_><_>23 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 3 -1.</_><_>22 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 6 -1.</_><_>22 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 0 2 8 -1.</_><_>22 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 6 -1.</_><_>23 1 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 1 2 8 -1.</_><_>22 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 2 2 16 -1.</_><_>23 2 1 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 10 -1.</_><_>22 4 1 5 2.</_><_>23 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 4 2 14 -1.</_><_>22 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 2 5 -1.</_><_>23 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 5 1 18 -1.</_><_>22 14 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 6 2 3 -1.</_><_>23 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 7 2 6 -1.</_><_>22 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 10 2 6 -1.</_><_>22 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 12 1 2 -1.</_><_>22 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 13 1 3 -1.</_><_>22 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 13 2 8 -1.</_><_>23 13 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 14 2 2 -1.</_><_>22 14 1 1 2.</_><_>23 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 15 2 2 -1.</_><_>22 15 1 1 2.</_><_>23 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>22 17 2 6 -1.</_><_>22 20 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 4 1 15 -1.</_><_>23 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 7 1 10 -1.</_><_>23 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects><_>23 18 1 6 -1.</_><_>23 21 1 3 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
