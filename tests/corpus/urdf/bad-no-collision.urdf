<?xml version="1.0"?>
<robot name="corpus">
  <link name="base_link">
  </link>
</robot>
