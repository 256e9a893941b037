<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="hw" from="hw_start" to="hw_end" numLanes="3" speed="40.0"/>
</edges>
