<ui>
  <style selector="button" bevl="flat"/>
  <button/>
</ui>