<?xml version="1.0"?>
<opencv_storage>

<haarcascade_pltzzz64x16_16STG type_id="opencv-haar-classifier">
  <size>
    64 16</size>
  <stages>
    <_>
      
      <trees>
        <_>
          
          <_>
            
            <feature>
              <rects>
                <_>
                  32 2 8 6 -1.</_>
                <_>
                  32 4 8 2 3.</_></rects>
              <tilted>0</tilted></feature>
            <threshold>1.6915600746870041e-002</threshold>
            <left_val>-9.5547717809677124e-001</left_val>
            <right_val>8.9129137992858887e-001</right_val></_></_>
        <_>
          
          <_>
            
            <feature>
              <rects>
                <_>
                  0 4 6 10 -1.</_>
                <_>
                  3 4 3 10 2.</_></rects>
              <tilted>0</tilted></feature>
            <threshold>2.4228349328041077e-002</threshold>
            <left_val>-9.2089319229125977e-001</left_val>
            <right_val>8.8723921775817871e-001</right_val></_></_>
        <_>
          
          <_>
            
            <feature>
              <rects>
                <_>
                  55 0 8 6 -1.</_>
                <_>
                  55 0 4 3 2.</_>
                <_>
                  59 3 4 3 2.</_></rects>
              <tilted>0</tilted></feature>
            <threshold>-1.0168660432100296e-002</threshold>
            <left_val>8.8940089941024780e-001</left_val>
            <right_val>-7.7847331762313843e-001</right_val></_></_>
        <_>
          
          <_>
            
            <feature>
              <rects>
                <_>
                  44 7 4 9 -1.</_>
                <_>
                  44 10 4 3 3.</_></rects>
              <tilted>0</tilted></feature>
            <threshold>2.0863260142505169e-003</threshold>
            <left_val>-8.7998157739639282e-001</left_val>
            <right_val>5.8651781082153320e-001</right_val></_></_></trees>
      <stage_threshold>-2.0683259963989258e+000</stage_threshold>
      <parent>-1</parent>
      <next>-1</next></_>
    </stages></haarcascade_pltzzz64x16_16STG>
</opencv_storage>