<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier"><stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <maxWeakCount>33</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount></featureParams>
  <stageNum>1</stageNum>
  <stages>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-2.3924100399017334e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 1 0 2.7325989678502083e-02 -1 -2 1 -7.0568458177149296e-03</internalNodes>
          <leafValues>
            -9.0600621700286865e-01 9.3385708332061768e-01
            -4.5859959721565247e-01</leafValues></_>
        <_>
          <internalNodes>0 1 2 -1.2538699805736542e-01 -1 -2 3 -1.1487299948930740e-01</internalNodes>
          <leafValues>
            7.2463721036911011e-01 5.3034168481826782e-01
            -8.3221220970153809e-01</leafValues></_>
        <_>
          <internalNodes>0 1 4 -5.8309938758611679e-02 -1 -2 5 -1.7684370279312134e-02</internalNodes>
          <leafValues>
            6.5408891439437866e-01 2.9482871294021606e-01
            -7.4809581041336060e-01</leafValues></_>
        <_>
          <internalNodes>0 1 6 3.5937170032411814e-03 -1 -2 7 -1.3436110457405448e-03</internalNodes>
          <leafValues>
            -5.0303918123245239e-01 6.5995341539382935e-01
            -5.5740857124328613e-01</leafValues></_>
        <_>
          <internalNodes>1 0 8 -2.1795940119773149e-03 -1 -2 9 1.1514870449900627e-02</internalNodes>
          <leafValues>
            -4.2016351222991943e-01 5.9694331884384155e-01
            -8.0508047342300415e-01</leafValues></_></weakClassifiers></_>
    </stages>
  <features>
    <_>
      <rects>
        <_>
          8 12 3 8 -1.</_>
        <_>
          8 16 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 11 8 9 -1.</_>
        <_>
          7 11 4 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 7 11 12 -1.</_>
        <_>
          8 11 11 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 7 8 -1.</_>
        <_>
          1 4 7 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 7 6 6 -1.</_>
        <_>
          7 9 6 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 7 4 -1.</_>
        <_>
          0 2 7 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 13 4 4 -1.</_>
        <_>
          18 13 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 15 2 3 -1.</_>
        <_>
          17 15 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 6 2 -1.</_>
        <_>
          2 13 2 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 0 6 6 -1.</_>
        <_>
          7 0 2 6 3.</_></rects></_>
    </features></cascade>
</opencv_storage>