<?xml version="1.0"?>
<!-- The link name on line 4 ends in the byte 0xF0, a UTF-8 lead byte with none of the three
     continuation bytes it announces. -->
<robot name="not_utf8"><link name="baseð"/>
</robot>
