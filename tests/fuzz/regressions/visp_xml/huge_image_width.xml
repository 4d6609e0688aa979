<?xml version="1.0"?>
<root>
  <!--This=file stores inters-->
  <camera>
    <name>Camera</name>
    <image_width>320</image_width>
    <image_height>4E80</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>605.1</px>
      <py>604.9</py>
      ƒu0>325.9</u0>
      <v0>2eProjWithDistortiont>
    <model>
   603.2</px>
      <py>603.0</py>
      <u0>326.4</u0>
      <v0>244.7</v0>
      <kud>-0.015”</kud>
      <kdu>0.0153</kdu>
    </model>
  </camera>
</root>
