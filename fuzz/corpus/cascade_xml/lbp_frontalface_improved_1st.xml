<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>45</height>
  <width>45</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000476837158e-001</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-001</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-001</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>256</maxCatCount>
    <featSize>1</featSize></featureParams>
  <stageNum>1</stageNum>
  <stages>
    
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-4.1617846488952637e+000</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 -1 -1 -17409 -1 -1 -1 -1 -1</internalNodes>
          <leafValues>
            -9.9726462364196777e-001 -3.8938775658607483e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 0 -1 -1 -21569 -20545 -1 -1 -20545 -1</internalNodes>
          <leafValues>
            -9.8648911714553833e-001 -2.5386649370193481e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -21569 -16449 1006578219 -20801 -16449 -1 -21585 -1</internalNodes>
          <leafValues>
            -9.6436238288879395e-001 -1.4039695262908936e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -1 -1 -16402 -4370 -1 -1 -1053010 -4456466</internalNodes>
          <leafValues>
            -8.4081345796585083e-001 3.8321062922477722e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -184747280 -705314819 1326353 1364574079 -131073 -5 2147481147 -1</internalNodes>
          <leafValues>
            -8.1084597110748291e-001 4.3495711684226990e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -142618625 -4097 -37269 -20933 872350430 -268476417 1207894255 2139032115</internalNodes>
          <leafValues>
            -7.3140043020248413e-001 4.3799084424972534e-001</leafValues></_></weakClassifiers></_>
    
    </stages>
  <features>
    <_>
      <rect>
        2 0 13 7</rect></_>
    <_>
      <rect>
        4 0 13 7</rect></_>
    <_>
      <rect>
        5 1 10 13</rect></_>
    <_>
      <rect>
        5 1 12 7</rect></_>
    <_>
      <rect>
        10 0 9 3</rect></_>
    <_>
      <rect>
        21 0 6 8</rect></_>
    </features></cascade>
</opencv_storage>