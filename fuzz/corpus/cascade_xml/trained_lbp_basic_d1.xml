<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>12</height>
  <width>12</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>4</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>256</maxCatCount>
    <featSize>1</featSize>
  </featureParams>
  <stageNum>3</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>1.</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -2147483469 -1056899060 65649 419430400 8421379 -2113927168 163848 -2004221425</internalNodes>
          <leafValues>-1. 1.</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>1.</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1 1359249871 -2147385344 268435464 1560608768 1611137162 1107296258 33554569 21053465</internalNodes>
          <leafValues>-1. 1.</leafValues></_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>1.</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 1620109453 553648128 4115 1409351680 32899 -1342177279 8 -1719627640</internalNodes>
          <leafValues>-1. 1.</leafValues></_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rect>0 0 3 3</rect></_>
    <_>
      <rect>0 0 3 4</rect></_>
    <_>
      <rect>0 0 4 3</rect></_>
  </features>
</cascade>
</opencv_storage>
