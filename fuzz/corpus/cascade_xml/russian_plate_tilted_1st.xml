<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>60</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000476837158e-001</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-001</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-001</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>1</stageNum>
  <stages>
    
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.3110191822052002e+000</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 1.0079263709485531e-002</internalNodes>
          <leafValues>
            -8.1339186429977417e-001 5.0277775526046753e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -2.2060684859752655e-002</internalNodes>
          <leafValues>
            7.9418992996215820e-001 -5.0896102190017700e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 0 -4.8777908086776733e-002</internalNodes>
          <leafValues>
            7.1656656265258789e-001 -4.1640335321426392e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 1 1.0387318208813667e-002</internalNodes>
          <leafValues>
            3.7618312239646912e-001 -8.5504144430160522e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -9.4083719886839390e-004</internalNodes>
          <leafValues>
            4.2658549547195435e-001 -5.7729166746139526e-001</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -8.2391249015927315e-003</internalNodes>
          <leafValues>
            8.2346975803375244e-001 -3.7503159046173096e-001</leafValues></_></weakClassifiers></_>
    
    </stages>
  <features>
    <_>
      <rects>
        <_>
          2 14 40 6 -1.</_>
        <_>
          2 17 40 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 16 16 -1.</_>
        <_>
          14 4 8 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 25 4 -1.</_>
        <_>
          8 15 25 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 21 6 -1.</_>
        <_>
          21 3 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          47 12 10 6 -1.</_>
        <_>
          52 12 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          48 5 3 12 -1.</_>
        <_>
          45 8 3 6 2.</_></rects>
      <tilted>1</tilted></_>
    </features></cascade>
</opencv_storage>