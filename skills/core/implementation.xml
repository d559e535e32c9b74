<library>
  <!-- How a parameter is instantiated for execution (paper, section III.C). -->
  <type id="python" prototype="dictionary">
    <meta>
      <member id="description">A Python implementation: the class named `class` in module `module`</member>
    </meta>
    <data>
      <clone id="module" prototype="string"/>
      <clone id="class" prototype="string"/>
    </data>
  </type>

  <type id="orocos" prototype="dictionary">
    <meta>
      <member id="description">A C++ implementation: the OROCOS component `component` of package `package` (kept as data; the workbench runs Python)</member>
    </meta>
    <data>
      <clone id="package" prototype="string"/>
      <clone id="component" prototype="string"/>
    </data>
  </type>
</library>
